# The Blender add-on "MorphoMap run import" (docs/meshes.md, "Back into Blender"), zipped the way
# Blender's Preferences > Add-ons > Install takes a package: the folder morphomap_import/ at the
# top of the zip. Only the listed sources go in (no __pycache__ a test run may have left), dated
# 2000-01-01 rather than by the checkout.
set(addon_sources __init__.py frames.py mesh_fill.py)
list(TRANSFORM addon_sources PREPEND morphomap_import/ OUTPUT_VARIABLE addon_members)
list(TRANSFORM addon_members PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/" OUTPUT_VARIABLE addon_files)
set(addon_output_dir "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/morphomap")
set(MORPHOMAP_BLENDER_ADDON_ZIP "${addon_output_dir}/morphomap_blender_addon.zip"
  CACHE INTERNAL "The Blender add-on's zip in the build tree (tests/blender)")
add_custom_command(OUTPUT "${MORPHOMAP_BLENDER_ADDON_ZIP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${addon_output_dir}"
  COMMAND ${CMAKE_COMMAND} -E tar cf "${MORPHOMAP_BLENDER_ADDON_ZIP}" --format=zip
          "--mtime=2000-01-01 00:00:00Z" -- ${addon_members}
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  DEPENDS ${addon_files}
  COMMENT "Zipping the Blender add-on: ${MORPHOMAP_BLENDER_ADDON_ZIP}")
add_custom_target(morphomap_blender_addon ALL DEPENDS "${MORPHOMAP_BLENDER_ADDON_ZIP}")
install(FILES "${MORPHOMAP_BLENDER_ADDON_ZIP}" DESTINATION "${CMAKE_INSTALL_DATADIR}/morphomap")
