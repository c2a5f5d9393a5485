find_package(GTest REQUIRED)
include(GoogleTest)

# morphomap_add_test(NAME SOURCES... [LINK ...] [LABELS ...]): one GoogleTest binary, its tests
# discovered when ctest runs (not at build time, so a sanitized build stays quick).
# Label "sanitized": the tests CI runs again in the sanitized tree (cmake/dev.sh; the kernel, the
# readers and the fuzz targets' kept inputs), built there by the target morphomap_sanitized_tests.
add_custom_target(morphomap_sanitized_tests)
function(morphomap_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LINK;LABELS")
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE morphomap_sdk GTest::gtest GTest::gtest_main GTest::gmock ${ARG_LINK})
  morphomap_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}")
  if("sanitized" IN_LIST ARG_LABELS)
    add_dependencies(morphomap_sanitized_tests ${name})
  endif()
endfunction()

add_subdirectory(unit)
if(MORPHOMAP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(integration)
add_subdirectory(sweep)     # morphomap sweep, here and through a real Slurm
add_subdirectory(fuzz)      # the fuzz targets' corpus and regression inputs (and the fuzzers themselves)
add_subdirectory(browser)   # the studio in headless Chromium (label browser)
if(TARGET morphomap_python)
  add_subdirectory(python)  # import morphomap (label python)
endif()
add_subdirectory(blender)   # the Blender add-on that imports a run (label python)

# The SDK's API reference (target api_reference, sdk/CMakeLists.txt) has what a pack author needs.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_test(NAME api_reference
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
            -DDOXYFILE=${PROJECT_BINARY_DIR}/docs/Doxyfile -DOUT=${PROJECT_BINARY_DIR}/docs/api
            -P ${PROJECT_SOURCE_DIR}/cmake/check_api_reference.cmake)
  set_tests_properties(api_reference PROPERTIES LABELS "docs")
endif()

# The component reference (docs/components/reference.md) says what the shipped specs say. The
# python pack's components are among them: a tree without that pack (the sanitized one) cannot
# check it.
if(TARGET morphomap_pack_python)
  add_test(NAME component_reference
    COMMAND ${CMAKE_COMMAND} -DMORPHOMAP=$<TARGET_FILE:morphomap>
            -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/components/reference.md -DMODE=check
            -P ${PROJECT_SOURCE_DIR}/cmake/component_reference.cmake)
endif()

# A pack built out of tree against the installed SDK, loaded beside the built-in packs. Both install
# tests build with the system's g++ and (pack_config_check) clang, against the install of this tree:
# the sanitized tree (clang, instrumented) is not what they check ("no-sanitize").
add_test(NAME third_party_pack
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/third_party_pack
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/third_party_pack
          -P ${CMAKE_CURRENT_SOURCE_DIR}/third_party_pack/run_test.cmake)
set_tests_properties(third_party_pack PROPERTIES LABELS "install;no-sanitize" RUN_SERIAL ON)

# find_package(MorphoMap) refuses a pack project of another compiler or C++ standard at configure
# time (the host would refuse the pack at load time).
find_program(MORPHOMAP_CLANGXX NAMES clang++ clang++-14)
if(MORPHOMAP_CLANGXX)
  add_test(NAME pack_config_check
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/pack_config_check
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pack_config_check -DCLANGXX=${MORPHOMAP_CLANGXX}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pack_config_check/run_test.cmake)
  set_tests_properties(pack_config_check PROPERTIES LABELS "install;no-sanitize" RUN_SERIAL ON)
endif()
