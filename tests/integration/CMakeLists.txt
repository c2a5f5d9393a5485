# Host + packs end to end: the built core pack, plus packs made only to be refused.
add_library(morphomap_test_pack_wrong_abi MODULE wrong_abi_pack.cpp)
add_library(morphomap_test_not_a_pack MODULE not_a_pack.cpp)
foreach(t morphomap_test_pack_wrong_abi morphomap_test_not_a_pack)
  set_target_properties(${t} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/bad_packs")
  target_link_libraries(${t} PRIVATE morphomap_sdk)
endforeach()

morphomap_add_test(host_tests SOURCES host_test.cpp LINK morphomap_engine)
add_dependencies(host_tests morphomap_pack_core morphomap_test_pack_wrong_abi morphomap_test_not_a_pack)
target_compile_definitions(host_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_BAD_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_packs"
  MORPHOMAP_TEST_SMOKE_MODEL="${PROJECT_SOURCE_DIR}/examples/smoke/model.json")
