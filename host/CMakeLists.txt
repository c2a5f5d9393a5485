# The host: plugin loading, model files, the process-line engine (a library, so tests and tools
# can drive it step by step) and the `morphomap` command line.
add_library(morphomap_engine STATIC src/pack_registry.cpp src/model.cpp src/engine.cpp)
target_include_directories(morphomap_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(morphomap_engine PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(morphomap_engine
  PUBLIC morphomap_sdk Boost::headers ${CMAKE_DL_LIBS}
  PRIVATE nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_engine)

add_executable(morphomap src/main.cpp src/scaffold.cpp)
target_link_libraries(morphomap PRIVATE morphomap_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap)
install(TARGETS morphomap EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
