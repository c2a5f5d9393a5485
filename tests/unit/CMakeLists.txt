morphomap_add_test(topology_tests
  SOURCES gmap_test.cpp grid_builders_test.cpp topology_properties_test.cpp topology_traversal_test.cpp
  validity_test.cpp cell_changes_test.cpp
  LINK TBB::tbb LABELS sanitized)

morphomap_add_test(geometry_tests
  SOURCES mesh_io_test.cpp primitives_test.cpp serialize_test.cpp soup_voxelizer_test.cpp
  write_atomically_test.cpp json_depth_test.cpp obj_text_test.cpp obj_reader_test.cpp
  mesh_materials_test.cpp off_ply_reader_test.cpp closest_point_test.cpp ply_writer_test.cpp
  vertex_color_test.cpp
  LINK TBB::tbb LABELS sanitized)

# CGAL's Generalized_map as an independent oracle (tests and benchmarks only).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  morphomap_add_test(cgal_oracle_tests SOURCES cgal_oracle_test.cpp LINK CGAL::CGAL LABELS oracle)
  # Voxel solids on their source surface and without leaks (issue 26), measured with CGAL's AABB
  # tree; the dragon cases skip themselves when examples/dragon_rifts/fetch_dragon.sh has not run.
  morphomap_add_test(solid_surface_tests SOURCES solid_surface_test.cpp soup_leak_test.cpp
    LINK CGAL::CGAL TBB::tbb LABELS oracle)
  target_compile_definitions(solid_surface_tests PRIVATE
    MORPHOMAP_TEST_MESH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/mesh_data")
else()
  message(WARNING "CGAL not found: the G-map oracle tests are not built (cmake/setup-debian.sh installs libcgal-dev)")
endif()

morphomap_add_test(codegen_tests SOURCES codegen_test.cpp LINK morphomap_codegen_lib)
# Snippets are C++ (docs/design/0018-snippets-as-cpp.md): every core snippet parses with clang from
# compile_commands.json (as clangd would), and MORPHOMAP_COMPONENT's persistence rule holds at
# compile time. Both read the core pack's generated headers: they run after a build.
find_program(MORPHOMAP_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
add_test(NAME snippet_syntax_check
  COMMAND ${CMAKE_COMMAND} -DMODE=syntax -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCLANG=${MORPHOMAP_CLANGXX} -P ${CMAKE_CURRENT_SOURCE_DIR}/snippet_check.cmake)
# compile-time checks: the sanitizer pass (same sources, other flags) does not repeat them
set_tests_properties(snippet_syntax_check PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: clang"
  LABELS no-sanitize)
add_test(NAME compiler_tag_names_clang
  COMMAND ${CMAKE_COMMAND} -DMODE=compiler_tag -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCLANG=${MORPHOMAP_CLANGXX} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compiler_tag_names_clang
    -P ${CMAKE_CURRENT_SOURCE_DIR}/snippet_check.cmake)
set_tests_properties(compiler_tag_names_clang PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: clang"
  LABELS no-sanitize)
add_test(NAME snippet_persistence_rule
  COMMAND ${CMAKE_COMMAND} -DMODE=persistence -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCODEGEN=$<TARGET_FILE:morphomap-codegen> -DCXX=${CMAKE_CXX_COMPILER}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/snippet_persistence_rule -P ${CMAKE_CURRENT_SOURCE_DIR}/snippet_check.cmake)
set_tests_properties(snippet_persistence_rule PROPERTIES LABELS no-sanitize)
find_package(ZLIB REQUIRED)  # the render tests read PNGs back with a decoder of their own
morphomap_add_test(render_tests SOURCES render_test.cpp run_render_test.cpp LINK morphomap_render GIF::GIF ZLIB::ZLIB)
morphomap_add_test(motion_tests SOURCES motion_test.cpp simulator_test.cpp LINK TBB::tbb LABELS sanitized)
add_test(NAME motion_cli_info COMMAND morphomap motion info ${CMAKE_CURRENT_SOURCE_DIR}/motion_data/two_points.csv --json)
set_tests_properties(motion_cli_info PROPERTIES PASS_REGULAR_EXPRESSION "\"points\": 2,[^}]*\"frames\": 2,[^}]*\"dimension\": 2")
morphomap_add_test(clusters_tests SOURCES clusters_test.cpp LABELS sanitized)
morphomap_add_test(split_tests SOURCES split_test.cpp append_test.cpp LABELS sanitized)
morphomap_add_test(rigid_fit_tests SOURCES rigid_fit_test.cpp)
morphomap_add_test(remove_cells_tests SOURCES remove_cells_test.cpp prune_test.cpp LABELS sanitized)

# The SDK's data-parallel per-frame routines against plain oracles (issue 10).
morphomap_add_test(frame_kernels_tests SOURCES frame_kernels_test.cpp flat_mesh_volume_test.cpp
                   LINK TBB::tbb)

# The checkpoint archive and the clusters in it (docs/design/0007-checkpoint-and-resume.md).
morphomap_add_test(state_archive_tests SOURCES state_archive_test.cpp)

# The parallel cell census of the run reports against a reference (issue 10).
morphomap_add_test(census_tests SOURCES census_test.cpp LINK TBB::tbb)

# The common start of the cluster animators and the pair sensors.
morphomap_add_test(animation_frames_tests SOURCES animation_frames_test.cpp)

# The change journal of the G-map kernel and the caches that update locally from it.
morphomap_add_test(journal_tests SOURCES journal_test.cpp LINK TBB::tbb LABELS sanitized)

# `morphomap pack build`'s reading of gcc, clang, morphomap-codegen and CMake messages (issue 23).
morphomap_add_test(build_diagnostics_tests SOURCES build_diagnostics_test.cpp
  LINK morphomap_engine nlohmann_json::nlohmann_json)
target_include_directories(build_diagnostics_tests PRIVATE "${PROJECT_SOURCE_DIR}/host/src")

# Zones updated locally after tears against a full recomputation, and with one and two threads.
morphomap_add_test(zone_update_tests SOURCES zone_update_test.cpp LINK TBB::tbb)
