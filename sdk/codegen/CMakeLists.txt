# morphomap-codegen: component spec + snippet -> generated C++ (the generation gap).
add_library(morphomap_codegen_lib STATIC src/spec_reader.cpp src/generator.cpp)
target_include_directories(morphomap_codegen_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(morphomap_codegen_lib PUBLIC morphomap_sdk PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
morphomap_target_warnings(morphomap_codegen_lib)

add_executable(morphomap-codegen main.cpp)
add_executable(MorphoMap::codegen ALIAS morphomap-codegen)
set_target_properties(morphomap-codegen PROPERTIES EXPORT_NAME codegen)
target_link_libraries(morphomap-codegen PRIVATE morphomap_codegen_lib CLI11::CLI11)
morphomap_target_warnings(morphomap-codegen)
install(TARGETS morphomap-codegen EXPORT MorphoMapTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
