# Host + packs end to end: the built core pack, plus packs made only to be refused.
add_library(morphomap_test_pack_wrong_abi MODULE wrong_abi_pack.cpp)
add_library(morphomap_test_not_a_pack MODULE not_a_pack.cpp)
foreach(t morphomap_test_pack_wrong_abi morphomap_test_not_a_pack)
  set_target_properties(${t} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/bad_packs")
  target_link_libraries(${t} PRIVATE morphomap_sdk)
endforeach()
add_library(morphomap_test_unresolved_pack MODULE unresolved_symbol_pack.cpp)
set_target_properties(morphomap_test_unresolved_pack PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/unresolved_packs")

# A pack made of specs during the test build: ports, optional inlets, a throwing component.
file(GLOB test_pack_specs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_pack/*.xml" "${CMAKE_CURRENT_SOURCE_DIR}/test_pack/*.json")
set(core_pack_dir "${MORPHOMAP_PACK_OUTPUT_DIR}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_packs")
set(MORPHOMAP_PACK_INSTALL_DIR_SAVED "${MORPHOMAP_PACK_INSTALL_DIR}")
unset(MORPHOMAP_PACK_INSTALL_DIR)  # a test pack is never installed
morphomap_add_component_pack(testpack VERSION 2.0.1 SPECS ${test_pack_specs})
# The documented way to provoke an ABI refusal (docs/components/abi.md): a pack stamped for ABI 999.
set(MORPHOMAP_PACK_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/stamped_packs")
morphomap_add_component_pack(stampedabi SOURCES stamped_abi_pack.cpp STAMP_ABI 999)
set(MORPHOMAP_PACK_INSTALL_DIR "${MORPHOMAP_PACK_INSTALL_DIR_SAVED}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${core_pack_dir}")

morphomap_add_test(host_tests SOURCES host_test.cpp ports_test.cpp LINK morphomap_engine)
add_dependencies(host_tests morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack morphomap_test_pack_wrong_abi morphomap_test_not_a_pack morphomap_pack_stampedabi morphomap_test_unresolved_pack)
target_compile_definitions(host_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_BAD_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_packs"
  MORPHOMAP_TEST_STAMPED_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/stamped_packs"
  MORPHOMAP_TEST_UNRESOLVED_PACK="${CMAKE_CURRENT_BINARY_DIR}/unresolved_packs/morphomap_test_unresolved_pack.so"
  MORPHOMAP_TEST_SMOKE_MODEL="${PROJECT_SOURCE_DIR}/examples/smoke/model.json")

# The tearing cloth end to end (issue 7): the example's scene and model through the core pack.
morphomap_add_test(fabric_tests SOURCES fabric_test.cpp LINK morphomap_engine)
add_dependencies(fabric_tests morphomap_pack_core morphomap_pack_physics)
target_compile_definitions(fabric_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing")

# The core pack's builders, clusterers, selectors and modifiers through the real engine (issue 7).
morphomap_add_test(core_components_tests SOURCES core_components_test.cpp core_topology_components_test.cpp
  LINK morphomap_engine)
add_dependencies(core_components_tests morphomap_pack_core)
target_compile_definitions(core_components_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}")

# Data-parallel frames give the same bytes with one thread and two, and fabric_frame_bench's plain
# baseline makes the model's frames (issue 10).
morphomap_add_test(parallel_frames_tests
  SOURCES parallel_frames_test.cpp ${PROJECT_SOURCE_DIR}/tests/bench/fabric_frame_plain.cpp
  LINK morphomap_engine TBB::tbb)
add_dependencies(parallel_frames_tests morphomap_pack_core)
target_include_directories(parallel_frames_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/bench")
target_compile_definitions(parallel_frames_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}")

# The core pack's motion sensors on hand-made motions, and the VTK series exporter read back.
morphomap_add_test(core_sensor_tests SOURCES sensors_test.cpp vtk_series_test.cpp
  LINK morphomap_engine pugixml::pugixml nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(core_sensor_tests morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack)
target_compile_definitions(core_sensor_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing")

# Checkpoints, resume (a run really killed), failures mid-way, and finer stepping (issue 5).
morphomap_add_test(resume_tests SOURCES resume_test.cpp stepping_test.cpp LINK morphomap_engine nlohmann_json::nlohmann_json)
add_dependencies(resume_tests morphomap morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack)
target_compile_definitions(resume_tests PRIVATE
  MORPHOMAP_TEST_BINARY="$<TARGET_FILE:morphomap>"
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing")

# Frame files written off the frame loop (issue 22): the same bytes, failures at their frame.
morphomap_add_test(background_write_tests SOURCES background_write_test.cpp
  LINK morphomap_engine nlohmann_json::nlohmann_json)
add_dependencies(background_write_tests morphomap_pack_core morphomap_pack_physics)
target_compile_definitions(background_write_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing")

# Resolution decoupling (issue 11): zones, zone animators and border tears through the core pack.
morphomap_add_test(fine_tear_tests SOURCES fine_tear_test.cpp LINK morphomap_engine TBB::tbb)
add_dependencies(fine_tear_tests morphomap_pack_core)
target_compile_definitions(fine_tear_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}")

# Cracks and fractures of 3D objects (issue 8): the examples' models end to end.
morphomap_add_test(fracture_tests SOURCES fracture_test.cpp imaginary_box_test.cpp plate_cracks_test.cpp
                   LINK morphomap_engine)
add_dependencies(fracture_tests morphomap_pack_core morphomap_pack_physics)
target_compile_definitions(fracture_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The exported surface of a voxel solid lies on its source at frame 0 (issue 26), measured with
# CGAL's AABB tree (a test dependency, as for the G-map oracle).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  morphomap_add_test(solid_export_tests SOURCES solid_export_test.cpp
    LINK morphomap_engine CGAL::CGAL LABELS oracle)
  add_dependencies(solid_export_tests morphomap_pack_core morphomap_pack_physics)
  target_compile_definitions(solid_export_tests PRIVATE
    MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
    MORPHOMAP_TEST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    MORPHOMAP_TEST_MESH_DIR="${PROJECT_SOURCE_DIR}/tests/unit/mesh_data")
endif()

# The model file's JSON Schema as the loader uses it; every example model validates (issue 5).
morphomap_add_test(model_schema_tests SOURCES model_schema_test.cpp LINK morphomap_engine nlohmann_json::nlohmann_json)
add_dependencies(model_schema_tests morphomap_pack_core)
target_include_directories(model_schema_tests PRIVATE "${PROJECT_SOURCE_DIR}/host/src")
target_compile_definitions(model_schema_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  MORPHOMAP_TEST_SCHEMA_FILE="${PROJECT_SOURCE_DIR}/host/schema/model.schema.json"
  MORPHOMAP_TEST_BUILD_SCHEMA_FILE="${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/morphomap/model.schema.json")

# The studio's server (issue 25): the session driven without sockets, the server over a real one
# on 127.0.0.1; every message the server sends is checked against the protocol's schema.
morphomap_add_test(studio_server_tests SOURCES studio_session_test.cpp studio_server_test.cpp
  studio_components_test.cpp studio_library_test.cpp
  LINK morphomap_studio nlohmann_json::nlohmann_json)
add_dependencies(studio_server_tests morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack)
target_include_directories(studio_server_tests SYSTEM PRIVATE "${VALIJSON_INCLUDE_DIR}")
# Asio's scheduler inlined into the test's client trips GCC 12's -Wnull-dereference (see host/).
target_compile_options(studio_server_tests PRIVATE -Wno-null-dereference)
target_compile_definitions(studio_server_tests PRIVATE
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_FABRIC_DIR="${PROJECT_SOURCE_DIR}/examples/fabric_tearing"
  MORPHOMAP_TEST_PLATE_DIR="${PROJECT_SOURCE_DIR}/examples/plate_cracks"
  MORPHOMAP_TEST_PROTOCOL_SCHEMA="${PROJECT_SOURCE_DIR}/host/studio/protocol.schema.json")

# The command's messages as a user sees them, the built binary run with arguments (issue 23).
morphomap_add_test(cli_tests SOURCES cli_test.cpp own_mesh_test.cpp LINK morphomap_codegen_lib nlohmann_json::nlohmann_json)
add_dependencies(cli_tests morphomap morphomap_pack_core morphomap_pack_physics morphomap_pack_testpack
  morphomap_test_pack_wrong_abi)
target_compile_definitions(cli_tests PRIVATE
  MORPHOMAP_TEST_BINARY="$<TARGET_FILE:morphomap>"
  MORPHOMAP_TEST_TEST_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_packs"
  MORPHOMAP_TEST_BAD_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_packs"
  MORPHOMAP_TEST_CORE_SPEC_DIR="${PROJECT_SOURCE_DIR}/component_specs/core"
  MORPHOMAP_TEST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# The library of process lines and models (issue 17): the command end to end, and the store, the
# bundles and insertion through their API.
morphomap_add_test(library_tests SOURCES library_cli_test.cpp library_store_test.cpp
  LINK morphomap_library nlohmann_json::nlohmann_json)
add_dependencies(library_tests morphomap morphomap_pack_core morphomap_pack_physics)
target_compile_definitions(library_tests PRIVATE
  MORPHOMAP_TEST_BINARY="$<TARGET_FILE:morphomap>"
  MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_TEST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
