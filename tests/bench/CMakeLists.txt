# Google Benchmark binaries. They are built with the tests so they cannot rot; they run by hand
# (see README.md here), except a one-iteration smoke run registered with ctest.
find_package(benchmark REQUIRED)
find_package(CGAL QUIET)

# simulator_bench: the mass-interaction simulator stepping a cloth of up to ~1,000,000 links
# (goal: >= 20 steps/s at 1M links). Smoke run: the 16 x 16 cloth only.
add_executable(simulator_bench simulator_bench.cpp)
target_link_libraries(simulator_bench PRIVATE morphomap_sdk benchmark::benchmark TBB::tbb)
morphomap_target_warnings(simulator_bench)
add_test(NAME simulator_bench_smoke
  COMMAND simulator_bench "--benchmark_filter=/16/" --benchmark_min_time=0)
set_tests_properties(simulator_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# fabric_frame_bench (issue 10): the fabric tearing model per frame through the host and the core
# pack (FabricFrame_Model) against the same frame as one plain function (FabricFrame_Plain), at
# 100, 316 and 1000 quads a side. bench.Stopwatch, a pack of this folder, times each component
# between two marks of a line. Smoke run: the 100 x 100 rows only (12 frames each).
set(core_pack_dir "${MORPHOMAP_PACK_OUTPUT_DIR}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/bench_packs")
set(MORPHOMAP_PACK_INSTALL_DIR_SAVED "${MORPHOMAP_PACK_INSTALL_DIR}")
unset(MORPHOMAP_PACK_INSTALL_DIR)  # a benchmark pack is never installed
morphomap_add_component_pack(bench VERSION 1.0.0 SPECS "${CMAKE_CURRENT_SOURCE_DIR}/bench_pack/Stopwatch.xml")
set(MORPHOMAP_PACK_INSTALL_DIR "${MORPHOMAP_PACK_INSTALL_DIR_SAVED}")
set(MORPHOMAP_PACK_OUTPUT_DIR "${core_pack_dir}")
add_executable(fabric_frame_bench fabric_frame_bench.cpp fabric_frame_plain.cpp)
target_link_libraries(fabric_frame_bench PRIVATE morphomap_engine morphomap_sdk benchmark::benchmark
                      nlohmann_json::nlohmann_json)
morphomap_target_warnings(fabric_frame_bench)
add_dependencies(fabric_frame_bench morphomap_pack_core morphomap_pack_bench)
if(TARGET morphomap_pack_python)  # FabricFrame_PythonSensor: the sensor written in Python
  add_dependencies(fabric_frame_bench morphomap_pack_python)
  target_compile_definitions(fabric_frame_bench PRIVATE MORPHOMAP_BENCH_PYTHON=1)
endif()
target_compile_definitions(fabric_frame_bench PRIVATE
  MORPHOMAP_BENCH_CORE_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}"
  MORPHOMAP_BENCH_PACK_DIR="${CMAKE_CURRENT_BINARY_DIR}/bench_packs"
  MORPHOMAP_BENCH_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/fabric_frame_model.json")
add_test(NAME fabric_frame_bench_smoke
  COMMAND fabric_frame_bench "--benchmark_filter=/100/" --benchmark_min_time=0)
set_tests_properties(fabric_frame_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# census_bench (issue 22): the cell census on the frame where a tear cuts a quad grid apart,
# carried through the cut and counted anew. Smoke run: the 64^2 grid only.
add_executable(census_bench census_bench.cpp)
target_link_libraries(census_bench PRIVATE morphomap_sdk benchmark::benchmark)
morphomap_target_warnings(census_bench)
add_test(NAME census_bench_smoke COMMAND census_bench "--benchmark_filter=/64" --benchmark_min_time=0)
set_tests_properties(census_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# fine_tear_bench (issue 11): ms per frame of a coarse motion driving a fine quad map through the
# engine and the core pack (zones, border selection, zone animators): 512^2 quads by 1,024 points
# and 2048^2 by 4,096. Smoke run: the 64^2 map by 16 points only.
add_executable(fine_tear_bench fine_tear_bench.cpp)
target_link_libraries(fine_tear_bench PRIVATE morphomap_engine morphomap_sdk benchmark::benchmark)
morphomap_target_warnings(fine_tear_bench)
add_dependencies(fine_tear_bench morphomap_pack_core morphomap_pack_physics)
# the integration tests' support header writes, loads and runs the model
target_include_directories(fine_tear_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/integration")
target_compile_definitions(fine_tear_bench PRIVATE MORPHOMAP_TEST_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}")
add_test(NAME fine_tear_bench_smoke
  COMMAND fine_tear_bench "--benchmark_filter=(FineFrame|FineTear)/64/" --benchmark_min_time=0)
set_tests_properties(fine_tear_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# studio_stream_bench (issue 25): what the studio adds to a frame of an N x N cloth (the engine's
# step, the flat mesh, the binary message) against the engine alone, and a tear frame's patch.
# Smoke run: N = 100 only.
add_executable(studio_stream_bench studio_stream_bench.cpp)
target_link_libraries(studio_stream_bench PRIVATE morphomap_studio morphomap_engine morphomap_sdk
                      benchmark::benchmark nlohmann_json::nlohmann_json)
morphomap_target_warnings(studio_stream_bench)
add_dependencies(studio_stream_bench morphomap_pack_core)
target_compile_definitions(studio_stream_bench PRIVATE
  MORPHOMAP_BENCH_CORE_PACK_DIR="${MORPHOMAP_PACK_OUTPUT_DIR}")
add_test(NAME studio_stream_bench_smoke
  COMMAND studio_stream_bench "--benchmark_filter=/100" --benchmark_min_time=0)
set_tests_properties(studio_stream_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# export_bench (issue 22): one frame of an n x n cloth written as OBJ, by ObjText and by OpenMesh's
# writer. Smoke run: n = 64 only.
add_executable(export_bench export_bench.cpp)
target_link_libraries(export_bench PRIVATE morphomap_sdk benchmark::benchmark)
morphomap_target_warnings(export_bench)
add_test(NAME export_bench_smoke
  COMMAND export_bench "--benchmark_filter=/64" --benchmark_min_time=0)
set_tests_properties(export_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

if(NOT CGAL_FOUND)
  message(WARNING "CGAL not found: gmap_bench (MorphoMap vs CGAL) is not built (cmake/setup-debian.sh installs libcgal-dev)")
  return()
endif()

# gmap_bench: MorphoMap's G-map kernel and CGAL's Generalized_map side by side.
add_executable(gmap_bench gmap_bench.cpp)
target_link_libraries(gmap_bench PRIVATE morphomap_sdk benchmark::benchmark CGAL::CGAL TBB::tbb)
morphomap_target_warnings(gmap_bench)

# Smoke run: the small sizes only (16 x 16 quads, 4 x 4 x 4 hexahedra), one iteration each
# (benchmark 1.7.1 takes --benchmark_min_time in seconds, without a unit; 0 stops after the first
# iteration). The rows check their cell counts on these sizes, so this also proves the builders.
add_test(NAME gmap_bench_smoke
  COMMAND gmap_bench "--benchmark_filter=/(16|4)(/|$)" --benchmark_min_time=0)
set_tests_properties(gmap_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# volume_frame_bench (issue 26): a 3-map's boundary per frame, FlatMesh against MeshExtraction, on
# a 100 x 100 x 10 hexahedral plate and the 64-voxel dragon (rows only when its PLY is cached).
# Smoke run: the 8 x 8 x 2 plate only.
add_executable(volume_frame_bench volume_frame_bench.cpp)
target_link_libraries(volume_frame_bench PRIVATE morphomap_sdk benchmark::benchmark)
target_include_directories(volume_frame_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit")  # dragon_mesh.hpp
morphomap_target_warnings(volume_frame_bench)
add_test(NAME volume_frame_bench_smoke
  COMMAND volume_frame_bench "--benchmark_filter=/plate_8x8x2" --benchmark_min_time=0)
set_tests_properties(volume_frame_bench_smoke PROPERTIES LABELS "bench;no-sanitize" TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
