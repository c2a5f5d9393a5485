# The core pack: every component is a spec + snippet in component_specs/core/.
file(GLOB core_specs CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/component_specs/core/*.xml"
  "${PROJECT_SOURCE_DIR}/component_specs/core/*.json")
morphomap_add_component_pack(core VERSION 0.1.0 SPECS ${core_specs})
