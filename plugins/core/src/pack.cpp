#include "components.hpp"
#include "morphomap/pack/define_pack.hpp"

MORPHOMAP_DEFINE_PACK("0.1.0", {
  morphomap::component_entry<morphomap::core::QuadGrid>(),
  morphomap::component_entry<morphomap::core::TearRow>(),
  morphomap::component_entry<morphomap::core::Wave>(),
  morphomap::component_entry<morphomap::core::ObjSequence>(),
})
