# The Blender add-on that imports a run folder (host/blender, docs/meshes.md "Back into Blender"):
# its reading of OBJ frames in plain Python (Debian's, with numpy, as Blender embeds), and the
# add-on installed from the zip the build makes into Debian's Blender, headless, on a run of
# examples/own_mesh; like python_in_blender, skipped with a message (exit 77) without blender.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "MorphoMap: no Python interpreter, the Blender add-on's tests are not registered")
  return()
endif()

add_test(NAME blender_addon_frames
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_frames.py)
set_tests_properties(blender_addon_frames PROPERTIES
  ENVIRONMENT "MORPHOMAP_BLENDER_ADDON_DIR=${PROJECT_SOURCE_DIR}/host/blender/morphomap_import"
  LABELS python SKIP_RETURN_CODE 77)

add_test(NAME blender_addon_import
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_addon_in_blender.py
          $<TARGET_FILE:morphomap> "${MORPHOMAP_BLENDER_ADDON_ZIP}"
          "${PROJECT_SOURCE_DIR}/examples/own_mesh/model.json")
set_tests_properties(blender_addon_import PROPERTIES
  ENVIRONMENT "MORPHOMAP_PLUGIN_PATH="
  LABELS python SKIP_RETURN_CODE 77 TIMEOUT 300)
