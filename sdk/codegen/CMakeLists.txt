# morphomap-codegen: component spec (+ snippet) -> generated C++ (the SDK issue fills it in).
add_executable(morphomap-codegen main.cpp)
target_link_libraries(morphomap-codegen PRIVATE morphomap_sdk CLI11::CLI11)
morphomap_target_warnings(morphomap-codegen)
install(TARGETS morphomap-codegen EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
