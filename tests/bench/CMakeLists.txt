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
