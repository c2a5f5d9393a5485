# morphomap_add_component_pack(NAME [SPECS spec...] [SOURCES src...] [LINK target...])
#
# Builds the component pack NAME as a loadable module named morphomap_pack_NAME.so, with hidden
# visibility (only the pack descriptor is exported), linked to the SDK only. In-tree packs land in
# the build tree's pack directory beside the host; out-of-tree packs land in their own build tree.
# SPECS are component specs turned into C++ by morphomap-codegen (the SDK issue wires them in).
if(NOT TARGET morphomap_packs)
  add_custom_target(morphomap_packs)
endif()

function(morphomap_add_component_pack name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SPECS;SOURCES;LINK")
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "morphomap_add_component_pack: pack name '${name}' must be lower case letters, digits and _")
  endif()
  set(target morphomap_pack_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME morphomap_pack_${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED MORPHOMAP_PACK_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${MORPHOMAP_PACK_OUTPUT_DIR}")
  endif()
  target_compile_definitions(${target} PRIVATE MORPHOMAP_PACK_NAME="${name}")
  target_link_libraries(${target} PRIVATE MorphoMap::sdk ${ARG_LINK})
  if(COMMAND morphomap_target_warnings)
    morphomap_target_warnings(${target})
  endif()
  add_dependencies(morphomap_packs ${target})
  if(DEFINED MORPHOMAP_PACK_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION "${MORPHOMAP_PACK_INSTALL_DIR}")
  endif()
endfunction()
