find_package(GTest REQUIRED)
include(GoogleTest)

# morphomap_add_test(NAME SOURCES... [LINK ...] [LABELS ...]): one GoogleTest binary, its tests
# discovered when ctest runs (not at build time, so a sanitized build stays quick).
function(morphomap_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LINK;LABELS")
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE morphomap_sdk GTest::gtest GTest::gtest_main GTest::gmock ${ARG_LINK})
  morphomap_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(unit)
if(MORPHOMAP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(integration)
