# Host + packs end to end: the built core pack, plus packs made only to be refused.
add_library(morphomap_test_pack_wrong_abi MODULE wrong_abi_pack.cpp)
add_library(morphomap_test_not_a_pack MODULE not_a_pack.cpp)
foreach(t morphomap_test_pack_wrong_abi morphomap_test_not_a_pack)
  set_target_properties(${t} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/bad_packs")
  target_link_libraries(${t} PRIVATE morphomap_sdk)
endforeach()

# A pack made of specs during the test build: ports, optional inlets, a throwing component.
file(GLOB test_pack_specs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_pack/*.xml" "${CMAKE_CURRENT_SOURCE_DIR}/test_pack/*.json")
set(core_pack_dir "${MORPHOMAP_PACK_OUTPUT_DIR}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_packs")
set(MORPHOMAP_PACK_INSTALL_DIR_SAVED "${MORPHOMAP_PACK_INSTALL_DIR}")
unset(MORPHOMAP_PACK_INSTALL_DIR)  # a test pack is never installed
morphomap_add_component_pack(testpack VERSION 2.0.1 SPECS ${test_pack_specs})
set(MORPHOMAP_PACK_INSTALL_DIR "${MORPHOMAP_PACK_INSTALL_DIR_SAVED}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${core_pack_dir}")

morphomap_add_test(host_tests SOURCES host_test.cpp ports_test.cpp LINK morphomap_engine)
add_dependencies(host_tests morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack morphomap_test_pack_wrong_abi morphomap_test_not_a_pack)
target_compile_definitions(host_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_BAD_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_packs"
  MORPHOMAP_TEST_SMOKE_MODEL="${PROJECT_SOURCE_DIR}/examples/smoke/model.json")

# The tearing cloth end to end (issue 7): the example's scene and model through the core pack.
morphomap_add_test(fabric_tests SOURCES fabric_test.cpp LINK morphomap_engine)
add_dependencies(fabric_tests morphomap_pack_core)
target_compile_definitions(fabric_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing")
