// A pack with no component, built with morphomap_add_component_pack(... STAMP_ABI n): the
// documented way for a pack author to see a host refuse a pack of another ABI.
#include "morphomap/pack/define_pack.hpp"

MORPHOMAP_DEFINE_PACK("1.0.0", {})
