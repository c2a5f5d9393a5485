# libmorphomap_sdk: what a component author links against.
set(MORPHOMAP_ABI_VERSION 9)  # 2: Component gained persistence/save_state/load_state; 3: enum and list parameters (ParamValue, ParamSpec::choices); 4: GMap keeps the cell records sew and unsew return (its layout grew); 5: GMap keeps material names and their library; 6: Clusters keeps the index weights and a log of dropped memberships, VertexZones and LocalRbfs updated locally (their layouts grew); 7: PolygonSoup keeps vertex colours (its layout grew); 8: State holds the run's background writer (Context::write_file), the mesh writers take a FileSink; 9: Clusters, LocalRbfs and MeshExtraction changed layout (neighbour rows, kernel columns, a lazy OpenMesh mesh)
configure_file(include/morphomap/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/morphomap/version.hpp" @ONLY)

# One concept per file under src/<area>/; every .cpp there is part of the SDK.
file(GLOB_RECURSE sdk_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(morphomap_sdk SHARED ${sdk_sources})
add_library(MorphoMap::sdk ALIAS morphomap_sdk)
set_target_properties(morphomap_sdk PROPERTIES
  OUTPUT_NAME morphomap_sdk
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME sdk)
target_include_directories(morphomap_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(morphomap_sdk
  PUBLIC glm::glm OpenMeshCore Boost::headers
  PRIVATE TBB::tbb Threads::Threads)
target_link_libraries(morphomap_sdk PRIVATE nlohmann_json::nlohmann_json  # scene files (motion/)
  pugixml::pugixml ZLIB::ZLIB)                                          # VTK files (geometry/)
# Boost.DLL on std::filesystem: packs need no Boost.Filesystem library.
target_compile_definitions(morphomap_sdk PUBLIC BOOST_DLL_USE_STD_FS)
morphomap_target_warnings(morphomap_sdk)

add_subdirectory(codegen)

install(TARGETS morphomap_sdk EXPORT MorphoMapTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/morphomap/version.hpp"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/morphomap)

# The SDK's API reference (Doxygen, from Debian): cmake --build build --target api_reference
# writes build/docs/api/html; the test api_reference checks it has what a pack author needs.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(MORPHOMAP_API_OUT "${PROJECT_BINARY_DIR}/docs/api")
  configure_file(doc/Doxyfile.in "${PROJECT_BINARY_DIR}/docs/Doxyfile" @ONLY)
  add_custom_target(api_reference
    COMMAND "${DOXYGEN_EXECUTABLE}" "${PROJECT_BINARY_DIR}/docs/Doxyfile"
    COMMENT "the SDK's API reference: ${MORPHOMAP_API_OUT}/html/index.html"
    VERBATIM)
else()
  message(STATUS "MorphoMap: doxygen not found: no api_reference target (cmake/setup-debian.sh installs it)")
endif()
