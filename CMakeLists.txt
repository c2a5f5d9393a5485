cmake_minimum_required(VERSION 3.25)
project(MorphoMap VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Animation of topological transformations: point motion, G-maps, and their free association")

# --- options -----------------------------------------------------------------
option(MORPHOMAP_WERROR "Treat compiler warnings as errors" OFF)
set(MORPHOMAP_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty = none)")
option(MORPHOMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MORPHOMAP_BUILD_BENCHMARKS "Build the Google Benchmark binaries under tests/bench" ON)
option(MORPHOMAP_BUILD_EXAMPLES "Register the examples as tests" ON)
# A cold build is mostly the same headers parsed again per source (85,000 lines for a small sdk
# file): batches of sources compiled as one cut that (docs/design/0025-build-time.md).
option(MORPHOMAP_UNITY_BUILD "Compile each target's sources in batches (quicker cold builds)" ON)
if(MORPHOMAP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 12)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(MorphoMapCcache)
include(MorphoMapWarnings)
include(MorphoMapSanitizers)
include(MorphoMapFuzz)

# The build tree mirrors the install tree, so the host finds its packs the same way in both:
# <prefix>/bin/morphomap and <prefix>/lib/morphomap/packs/*.so
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(MORPHOMAP_PACK_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/morphomap/packs")
set(MORPHOMAP_PACK_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${MORPHOMAP_PACK_INSTALL_DIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# --- dependencies (Debian packages; cmake/setup-debian.sh installs them) -------
find_package(Boost 1.74 REQUIRED)  # header-only parts: DLL (with std::filesystem), Graph
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(GIF REQUIRED)  # morphomap render --gif / run --gif (giflib)
find_package(ZLIB REQUIRED)  # compressed VTK series (geometry/vtk_export.cpp)

include(MorphoMapPack)

add_subdirectory(sdk)
add_subdirectory(host)
add_subdirectory(plugins)

if(MORPHOMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(MORPHOMAP_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
endif()
if(MORPHOMAP_FUZZ AND NOT MORPHOMAP_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # the fuzz targets alone (their tree builds no other test)
endif()

# --- install + package config for out-of-tree packs ----------------------------
include(CMakePackageConfigHelpers)
install(EXPORT MorphoMapTargets NAMESPACE MorphoMap:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MorphoMap")
configure_package_config_file(cmake/MorphoMapConfig.cmake.in
  "${PROJECT_BINARY_DIR}/MorphoMapConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MorphoMap"
  PATH_VARS MORPHOMAP_PACK_INSTALL_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/MorphoMapConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/MorphoMapConfig.cmake"
  "${PROJECT_BINARY_DIR}/MorphoMapConfigVersion.cmake"
  cmake/MorphoMapPack.cmake
  cmake/MorphoMapWarnings.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MorphoMap")
