# ctest driver: install MorphoMap into a scratch prefix, build this pack against it with
# find_package(MorphoMap) only, and run a model that uses it beside the built-in core pack.
# -DBUILD_DIR=<main build> -DSOURCE_DIR=<this folder> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/prefix/bin/morphomap" --plugins "${WORK_DIR}/build" run "${SOURCE_DIR}/model.json"
    --out "${WORK_DIR}/out" --quiet)
file(READ "${WORK_DIR}/out/vertex_counts.txt" counts)
# a 4 x 4 grid has 25 vertices; each torn edge from the border splits one more (the last also its end)
if(NOT counts STREQUAL "0 26\n1 27\n2 28\n3 30\n")
  message(FATAL_ERROR "unexpected vertex counts from the third-party pack:\n${counts}")
endif()

# `cmake --install` of the pack, with no option, puts it where the installed host finds it
run(${CMAKE_COMMAND} --install "${WORK_DIR}/build")
file(GLOB installed "${WORK_DIR}/prefix/lib*/morphomap/packs/*thirdparty*")
if(NOT installed)
  message(FATAL_ERROR "cmake --install of the pack put nothing in the prefix's pack folder")
endif()
run("${WORK_DIR}/prefix/bin/morphomap" run "${SOURCE_DIR}/model.json" --out "${WORK_DIR}/out-installed" --quiet)
file(READ "${WORK_DIR}/out-installed/vertex_counts.txt" installed_counts)
if(NOT installed_counts STREQUAL counts)
  message(FATAL_ERROR "the installed pack, found without --plugins, counted otherwise:\n${installed_counts}")
endif()

# `morphomap new-component` writes a spec, a snippet and a CMakeLists that build and load as they are
run("${WORK_DIR}/prefix/bin/morphomap" new-component --pack scratch --family sensor --name Probe --root "${WORK_DIR}/scratch")
run(${CMAKE_COMMAND} -S "${WORK_DIR}/scratch" -B "${WORK_DIR}/scratch/build" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/scratch/build")
run("${WORK_DIR}/prefix/bin/morphomap" --plugins "${WORK_DIR}/scratch/build" describe scratch.Probe --json)
if(NOT last_output MATCHES "\"family\": \"sensor\"")
  message(FATAL_ERROR "the scaffolded component does not describe itself as a sensor:\n${last_output}")
endif()

# A malformed spec stops the build with its message printed once, prefixed once, even when the
# build runs its codegen steps two at a time.
set(spec "${WORK_DIR}/scratch/component_specs/scratch/Probe.xml")
file(READ "${spec}" text)
string(REPLACE "default=\"1\"" "default=\"one\"" text "${text}")
file(WRITE "${spec}" "${text}")
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/scratch/build" --parallel 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "Probe.xml:3: default=\"one\" is not a real" said "${out}${err}")
list(LENGTH said times)
if(rc EQUAL 0 OR NOT times EQUAL 1 OR "${out}${err}" MATCHES "morphomap-codegen: morphomap-codegen:")
  message(FATAL_ERROR "a malformed spec should fail the build with its message once (rc ${rc}, said ${times} times):\n${out}\n${err}")
endif()
message(STATUS "third-party pack built out of tree and ran beside core, installed where the host finds it; a scaffolded pack built and loaded; a malformed spec said once")
