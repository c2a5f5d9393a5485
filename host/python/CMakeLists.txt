# `import morphomap` (docs/python.md): a pybind11 module over the engine library. Built against
# Debian's Python (/usr/bin/python3), the one Debian's Blender embeds, not whichever python comes
# first on PATH. Built into <build>/lib/morphomap/python, as it is installed under <prefix>: the
# module finds the packs at ../packs in both (PYTHONPATH=<build>/lib/morphomap/python).
option(MORPHOMAP_BUILD_PYTHON "Build the Python module (import morphomap)" ON)
if(NOT MORPHOMAP_BUILD_PYTHON)
  return()  # the sanitized tree: a Python interpreter would need the sanitizer runtime preloaded
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "MorphoMap: no Python module (needs python3-dev and pybind11-dev)")
  return()
endif()

set(MORPHOMAP_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/morphomap/python" CACHE INTERNAL "")
set(MORPHOMAP_PYTHON_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${MORPHOMAP_PYTHON_DIR}" CACHE INTERNAL "")
# NO_EXTRAS: no LTO (the engine library it links is built without it) and no stripping.
pybind11_add_module(morphomap_python MODULE NO_EXTRAS
  python_module.cpp python_run.cpp python_arrays.cpp python_errors.cpp)
set_target_properties(morphomap_python PROPERTIES
  OUTPUT_NAME morphomap
  LIBRARY_OUTPUT_DIRECTORY "${MORPHOMAP_PYTHON_OUTPUT_DIR}"
  BUILD_RPATH "$ORIGIN/../.."
  INSTALL_RPATH "$ORIGIN/../..")
# spec_json.hpp: the components' JSON, one shape with `morphomap components --json`
target_include_directories(morphomap_python PRIVATE "${PROJECT_SOURCE_DIR}/host/src")
target_link_libraries(morphomap_python PRIVATE morphomap_engine nlohmann_json::nlohmann_json)
morphomap_target_warnings(morphomap_python)
install(TARGETS morphomap_python LIBRARY DESTINATION "${MORPHOMAP_PYTHON_DIR}")
# The Blender add-on ("Tear with MorphoMap"), beside the other shared files.
install(FILES blender/morphomap_tear.py DESTINATION "${CMAKE_INSTALL_DATADIR}/morphomap/blender")
