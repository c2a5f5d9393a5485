# Browser tests of the studio (docs/design/0016-studio.md): Node's test runner drives Debian's
# chromium headless through playwright-core (from host/studio/node_modules; no browser download).
# Label "browser"; "no-sanitize": the sanitizer pass skips them (the host is not the one tested).
find_program(MORPHOMAP_NODE node)
find_program(MORPHOMAP_CHROMIUM NAMES chromium chromium-browser)
if(NOT MORPHOMAP_NODE OR NOT MORPHOMAP_CHROMIUM OR NOT TARGET morphomap_studio_assets)
  if(DEFINED ENV{CI})  # CI must run the browser tests, never pass without them
    message(FATAL_ERROR "browser tests: node, chromium or the studio's front end missing under CI; cmake/setup-debian.sh installs them")
  endif()
  message(STATUS "browser tests: node, chromium or the studio's front end missing, not registered")
  return()
endif()

file(GLOB browser_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.test.mjs")
foreach(test_file IN LISTS browser_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME browser_${name}
    COMMAND "${MORPHOMAP_NODE}" --test --test-reporter=spec "${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(browser_${name} PROPERTIES
    LABELS "browser;no-sanitize" TIMEOUT 1500 RUN_SERIAL ON
    ENVIRONMENT "MORPHOMAP_BIN=$<TARGET_FILE:morphomap>;MORPHOMAP_BUILD_DIR=${PROJECT_BINARY_DIR};MORPHOMAP_CHROMIUM=${MORPHOMAP_CHROMIUM};MORPHOMAP_STUDIO_DIR=${PROJECT_SOURCE_DIR}/host/studio")
endforeach()
