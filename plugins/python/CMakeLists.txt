# The python pack (docs/design/0031-python-components.md): components written in Python, each a
# spec (the format of component_specs/) beside a .py file with process(ctx), found on the plugin
# path. It embeds the Python the module is built for (/usr/bin/python3, Debian's), and is not
# built where the module is not (MORPHOMAP_BUILD_PYTHON=OFF: the sanitized tree).
if(NOT MORPHOMAP_BUILD_PYTHON)
  return()
endif()
# Python3_EXECUTABLE: the module's (host/python/CMakeLists.txt: /usr/bin/python3 by default)
find_package(Python3 COMPONENTS Interpreter Development.Embed)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_Development.Embed_FOUND OR NOT pybind11_FOUND)
  message(STATUS "MorphoMap: no python pack, components in Python need python3-dev and pybind11-dev")
  return()
endif()

set(python_pack_version 0.1.0)
morphomap_add_component_pack(python VERSION ${python_pack_version}
  SOURCES src/pack_entry.cpp src/component_files.cpp src/python_component.cpp
          src/interpreter.cpp src/context.cpp src/port_values.cpp
  LINK pybind11::embed morphomap_codegen_lib)
target_compile_definitions(morphomap_pack_python PRIVATE
  MORPHOMAP_PYTHON_PACK_VERSION="${python_pack_version}"
  MORPHOMAP_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}")

# The pack's own components (a spec beside a .py), beside it in <packs>/python/ in the build tree
# as after an install, where the pack looks on every plugin directory.
file(GLOB python_components CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/components/*.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/components/*.json"
  "${CMAKE_CURRENT_SOURCE_DIR}/components/*.py")
set(copied "")
foreach(file IN LISTS python_components)
  get_filename_component(name "${file}" NAME)
  set(out "${MORPHOMAP_PACK_OUTPUT_DIR}/python/${name}")
  add_custom_command(OUTPUT "${out}" COMMAND "${CMAKE_COMMAND}" -E copy "${file}" "${out}"
    DEPENDS "${file}" VERBATIM)
  list(APPEND copied "${out}")
endforeach()
add_custom_target(morphomap_python_components ALL DEPENDS ${copied})
add_dependencies(morphomap_pack_python morphomap_python_components)
install(FILES ${python_components} DESTINATION "${MORPHOMAP_PACK_INSTALL_DIR}/python")
