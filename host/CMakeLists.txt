# The host: plugin loading, model files, the process-line engine (a library, so tests and tools
# can drive it step by step) and the `morphomap` command line.
add_library(morphomap_engine STATIC
  src/pack_registry.cpp src/flow_pack.cpp src/model.cpp src/line_compiler.cpp src/model_graph.cpp src/engine.cpp)
target_include_directories(morphomap_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(morphomap_engine PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(morphomap_engine
  PUBLIC morphomap_sdk Boost::headers ${CMAKE_DL_LIBS}
  PRIVATE nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_engine)

add_executable(morphomap src/main.cpp src/scaffold.cpp src/motion_cli.cpp)
target_link_libraries(morphomap PRIVATE morphomap_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap)
install(TARGETS morphomap EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `morphomap render`: offscreen OpenGL through Mesa's OSMesa (no display, no GPU needed), PNGs
# through zlib. A library, so the tests render too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(ZLIB REQUIRED)
add_library(morphomap_render STATIC
  src/render/image.cpp src/render/png.cpp src/render/digit_font.cpp src/render/contact_sheet.cpp
  src/render/frame_files.cpp src/render/render_mesh.cpp src/render/camera.cpp
  src/render/offscreen_renderer.cpp src/render/render_job.cpp src/render/render_command.cpp)
target_include_directories(morphomap_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(morphomap_render
  PUBLIC morphomap_sdk CLI11::CLI11
  PRIVATE PkgConfig::OSMESA ZLIB::ZLIB nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_render)
target_link_libraries(morphomap PRIVATE morphomap_render)
