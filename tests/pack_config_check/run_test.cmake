# ctest driver: find_package(MorphoMap) refuses, at configure time and naming both, a pack
# project whose compiler or C++ standard its host would refuse at load time.
# -DBUILD_DIR=<main build> -DSOURCE_DIR=<this folder> -DWORK_DIR=<scratch> -DCLANGXX=<clang++>
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
function(configure_expecting tag expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/${tag}"
                          "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX REPLACE "[ \t\r\n]+" " " said "${out}${err}")  # CMake wraps its messages
  if(rc EQUAL 0 OR NOT said MATCHES "${expected}")
    message(FATAL_ERROR "${tag}: configure should fail saying '${expected}' (rc ${rc}):\n${out}\n${err}")
  endif()
endfunction()
configure_expecting(clang "was built with GNU [0-9]+, this project compiles with Clang [0-9]+"
                    "-DCMAKE_CXX_COMPILER=${CLANGXX}")
configure_expecting(cxx17 "CMAKE_CXX_STANDARD is 17, this MorphoMap's host is C[+][+]20"
                    -DCMAKE_CXX_STANDARD=17)
message(STATUS "a pack with another compiler or C++ standard was refused at configure time")
