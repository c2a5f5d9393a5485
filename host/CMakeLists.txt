# The host: plugin loading, model files, the process-line engine (a library, so tests and tools
# can drive it step by step) and the `morphomap` command line.
add_library(morphomap_engine STATIC
  src/pack_registry.cpp src/process_line/flow_pack.cpp src/model.cpp
  src/process_line/line_compiler.cpp src/model_graph.cpp src/engine.cpp
  src/engine_snapshot.cpp src/process_line/process_lines.cpp
  src/process_line/line_cursor.cpp src/checkpoint.cpp src/port_archive.cpp src/spec_json.cpp
  src/build_diagnostics.cpp src/child_process.cpp src/pack_build.cpp)
target_include_directories(morphomap_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(morphomap_engine PUBLIC BOOST_DLL_USE_STD_FS)
# Where the installed packs are, seen from the executable's folder (the build tree mirrors the
# install tree): lib/morphomap/packs, or lib/x86_64-linux-gnu/morphomap/packs under /usr.
file(RELATIVE_PATH morphomap_packs_from_bin "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${MORPHOMAP_PACK_INSTALL_DIR}")
set_source_files_properties(src/pack_registry.cpp PROPERTIES COMPILE_DEFINITIONS
                            "MORPHOMAP_PACKS_FROM_BIN=\"${morphomap_packs_from_bin}\"")
# `morphomap pack build` builds against the SDK the host was installed with (its config, seen
# from the executable's folder) and with the compiler the host was built with.
file(RELATIVE_PATH morphomap_config_from_bin "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/cmake/MorphoMap")
set_source_files_properties(src/pack_build.cpp PROPERTIES COMPILE_DEFINITIONS
  "MORPHOMAP_CONFIG_FROM_BIN=\"${morphomap_config_from_bin}\";MORPHOMAP_HOST_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\"")
target_link_libraries(morphomap_engine
  PUBLIC morphomap_sdk Boost::headers ${CMAKE_DL_LIBS}
  PRIVATE nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_engine)

# The library of process lines and models (docs/design/0021-library.md): one SQLite file through
# Debian's libsqlite3. A library of its own, so the tests drive the store without the command.
find_package(SQLite3 REQUIRED)
add_library(morphomap_library STATIC
  src/library/sqlite_db.cpp src/library/entry.cpp src/library/library_store.cpp
  src/library/line_walk.cpp src/library/entry_extraction.cpp src/library/entry_insertion.cpp
  src/library/library_bundle.cpp src/library/line_references.cpp src/library/entry_text.cpp)
target_include_directories(morphomap_library PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(morphomap_library
  PUBLIC morphomap_engine nlohmann_json::nlohmann_json SQLite::SQLite3)
morphomap_target_warnings(morphomap_library)

add_executable(morphomap src/main.cpp src/library/library_command.cpp src/cli_common.cpp src/run_command.cpp src/model_commands.cpp
  src/pack_command.cpp src/motion_cli.cpp src/edge_stretch.cpp src/component_reference.cpp)
target_link_libraries(morphomap PRIVATE morphomap_engine morphomap_library morphomap_studio CLI11::CLI11 nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap)
# docs/components/reference.md from the shipped packs' specs; the test component_reference checks
# it is up to date
add_custom_target(component_reference
  COMMAND ${CMAKE_COMMAND} -DMORPHOMAP=$<TARGET_FILE:morphomap>
          -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/components/reference.md -DMODE=write
          -P ${PROJECT_SOURCE_DIR}/cmake/component_reference.cmake
  DEPENDS morphomap morphomap_packs
  COMMENT "docs/components/reference.md from the specs"
  VERBATIM)
install(TARGETS morphomap EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `morphomap render`: offscreen OpenGL through Mesa's OSMesa (no display, no GPU needed), PNGs
# through libpng. A library, so the tests render too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(morphomap_render STATIC
  src/render/image.cpp src/render/png.cpp src/render/bitmap_font.cpp src/render/contact_sheet.cpp
  src/render/frame_files.cpp src/render/render_mesh.cpp src/render/material_colors.cpp
  src/render/camera.cpp
  src/render/offscreen_renderer.cpp src/render/render_job.cpp src/render/render_command.cpp
  src/render/gif.cpp src/render/run_renderer.cpp src/render/run_render_flags.cpp)
target_include_directories(morphomap_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(morphomap_render
  PUBLIC morphomap_sdk CLI11::CLI11
  PRIVATE PkgConfig::OSMESA PNG::PNG GIF::GIF nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_render)
target_link_libraries(morphomap PRIVATE morphomap_render)

# `morphomap sweep` (docs/design/0021-sweeps.md): many runs of one model as processes of this
# binary, here or as a Slurm job array, and their contact sheet. A library, so tests reach its
# parts without the command line.
add_library(morphomap_sweep STATIC
  src/sweep/sweep_cases.cpp src/sweep/sweep_manifest.cpp src/sweep/sweep_case_run.cpp
  src/sweep/sweep_local.cpp src/sweep/sweep_slurm.cpp src/sweep/sweep_sheet.cpp
  src/sweep/sweep_start.cpp)
find_package(Threads REQUIRED)
target_include_directories(morphomap_sweep PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(morphomap_sweep
  PUBLIC morphomap_engine morphomap_render CLI11::CLI11 Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_sweep)
target_sources(morphomap PRIVATE src/sweep/sweep_command.cpp)
target_link_libraries(morphomap PRIVATE morphomap_sweep)

# The model file's JSON Schema: host/schema/model.schema.json is the one source. The loader
# validates against a copy compiled in (a moved install still has it); editors read the file
# installed beside the host, share/morphomap/model.schema.json (the build tree has it there too).
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp REQUIRED)
set(morphomap_model_schema "${CMAKE_CURRENT_SOURCE_DIR}/schema/model.schema.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${morphomap_model_schema}")
file(READ "${morphomap_model_schema}" MORPHOMAP_MODEL_SCHEMA_TEXT)
configure_file(src/model_schema_text.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/model_schema_text.cpp" @ONLY)
configure_file("${morphomap_model_schema}" "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/morphomap/model.schema.json" COPYONLY)
target_sources(morphomap_engine PRIVATE src/model_schema.cpp src/model_migration.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/model_schema_text.cpp")
target_include_directories(morphomap_engine SYSTEM PRIVATE "${VALIJSON_INCLUDE_DIR}")
install(FILES "${morphomap_model_schema}" DESTINATION "${CMAKE_INSTALL_DATADIR}/morphomap")

# The studio's front end (TypeScript, bundled when node and npm are found).
add_subdirectory(studio)

# `morphomap studio` (docs/design/0016-studio.md): the server side, Boost.Beast on one thread. A
# library, so the tests drive the session without sockets and the server on a real one. The
# protocol's schema (host/studio/protocol.schema.json) is compiled in, like the model's.
find_package(Threads REQUIRED)
set(morphomap_protocol_schema "${CMAKE_CURRENT_SOURCE_DIR}/studio/protocol.schema.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${morphomap_protocol_schema}")
file(READ "${morphomap_protocol_schema}" MORPHOMAP_PROTOCOL_SCHEMA_TEXT)
configure_file(src/studio/protocol_schema_text.cpp.in
  "${CMAKE_CURRENT_BINARY_DIR}/protocol_schema_text.cpp" @ONLY)
# The session (the protocol, apart from any socket; what the fuzz target drives) and the server
# around it (Boost.Beast, the command), two libraries: the fuzz build needs only the first.
add_library(morphomap_studio_session STATIC
  src/studio/studio_protocol.cpp src/studio/outlet_summary.cpp src/studio/frame_geometry.cpp
  src/studio/model_structure.cpp src/studio/studio_files.cpp src/studio/studio_session.cpp
  src/studio/studio_session_commands.cpp src/studio/studio_session_run.cpp
  src/studio/studio_session_components.cpp src/studio/component_workshop.cpp src/scaffold.cpp
  src/studio/studio_library.cpp src/studio/studio_session_library.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/protocol_schema_text.cpp")
target_include_directories(morphomap_studio_session PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_include_directories(morphomap_studio_session SYSTEM PRIVATE "${VALIJSON_INCLUDE_DIR}")
target_link_libraries(morphomap_studio_session
  PUBLIC morphomap_engine morphomap_library nlohmann_json::nlohmann_json Boost::headers
  Threads::Threads morphomap_codegen_lib)
morphomap_target_warnings(morphomap_studio_session)
add_library(morphomap_studio STATIC
  src/studio/studio_http.cpp src/studio/studio_server.cpp src/studio/studio_command.cpp)
target_link_libraries(morphomap_studio
  PUBLIC morphomap_studio_session CLI11::CLI11)
morphomap_target_warnings(morphomap_studio)
# Asio's scheduler, inlined into our code, trips GCC 12's -Wnull-dereference (a false positive in
# Boost 1.74's headers: the thread_info pointer is checked by the caller).
set_source_files_properties(src/studio/studio_server.cpp src/studio/studio_command.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")

# `import morphomap` (docs/python.md).
add_subdirectory(python)

# The Blender add-on that imports a run folder, as a zip (docs/meshes.md).
add_subdirectory(blender)
