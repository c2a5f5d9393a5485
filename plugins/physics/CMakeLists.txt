# The physics pack: motion made inside a model run, by the SDK's mass-interaction simulator.
file(GLOB physics_specs CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/component_specs/physics/*.xml"
  "${PROJECT_SOURCE_DIR}/component_specs/physics/*.json")
morphomap_add_component_pack(physics VERSION 0.1.0 SPECS ${physics_specs})
