# Writes or checks docs/components/reference.md: `morphomap components --markdown`, the reference
# of every component of the shipped packs (those the built host finds by default).
# cmake -DMORPHOMAP=<host> -DREFERENCE=<file> -DMODE=write|check -P component_reference.cmake
set(ENV{MORPHOMAP_PLUGIN_PATH} "")  # the shipped packs only
execute_process(COMMAND "${MORPHOMAP}" components --markdown
                RESULT_VARIABLE rc OUTPUT_VARIABLE reference ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "morphomap components --markdown failed (${rc}): ${err}")
endif()
if(MODE STREQUAL "write")
  file(WRITE "${REFERENCE}" "${reference}")
  message(STATUS "wrote ${REFERENCE}")
  return()
endif()
file(READ "${REFERENCE}" committed)
if(NOT committed STREQUAL reference)
  message(FATAL_ERROR "${REFERENCE} is not what the specs say now (a spec changed): regenerate it "
                      "with `cmake --build build --target component_reference` and commit it")
endif()
message(STATUS "${REFERENCE} is up to date with the specs")
