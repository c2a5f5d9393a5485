# The core pack. Its components move to spec + snippet form (component_specs/core/) with the SDK's codegen.
morphomap_add_component_pack(core
  SOURCES src/pack.cpp src/quad_grid.cpp src/tear_row.cpp src/wave.cpp src/obj_sequence.cpp)
