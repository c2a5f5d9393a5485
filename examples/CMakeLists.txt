# Every example runs through the real command line as a test: exit code 0 and run.json written.
file(GLOB example_models RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/model.json")
foreach(model IN LISTS example_models)
  get_filename_component(name "${model}" DIRECTORY)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  add_test(NAME example_${name}
    COMMAND ${CMAKE_COMMAND} -E env --unset=MORPHOMAP_PLUGIN_PATH
            $<TARGET_FILE:morphomap> run "${CMAKE_CURRENT_SOURCE_DIR}/${model}" --out "${out}" --quiet)
  add_test(NAME example_${name}_report COMMAND ${CMAKE_COMMAND} -E cat "${out}/run.json")
  set_tests_properties(example_${name}_report PROPERTIES DEPENDS example_${name}
    PASS_REGULAR_EXPRESSION "\"status\": \"ok\"")
endforeach()
