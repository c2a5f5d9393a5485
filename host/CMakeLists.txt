# The `morphomap` command line.
add_executable(morphomap src/main.cpp)
target_link_libraries(morphomap PRIVATE morphomap_sdk CLI11::CLI11 nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap)
install(TARGETS morphomap EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
