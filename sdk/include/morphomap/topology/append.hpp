#pragma once
// Several objects in one map: a copy of one map appended to another as new connected components,
// so that one motion can drive a bar, a torus and a cone together.

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// Appends a copy of `from` (its live darts and involutions) to `into`, which must have the same
/// dimension; the copy's darts follow `into`'s, in `from`'s order. Cell ids are renumbered from the
/// orbits, which resets attribute values: only the vertex "position" of both maps is kept (the
/// copy's position column is created in `into` if missing). Meant for building, before anything
/// else puts attributes on the map. Throws std::invalid_argument on different dimensions.
void append_map(GMap& into, const GMap& from);

}  // namespace morphomap
