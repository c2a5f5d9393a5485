// @helpers
#include "morphomap/component/primitive_shape.hpp"
#include "morphomap/topology/append.hpp"

// @process
// Builds the shape, then appends it to the map there is (or starts the map with it).
GMap shape = make_primitive_shape(param);
auto& current = context.state().gmap;
if (!current) {
  context.set_gmap(std::move(shape));
  return;
}
if (current->dimension() != shape.dimension())
  throw ComponentError("the map is a " + std::to_string(current->dimension()) + "-map but this " +
                       param.shape + " is a " + std::to_string(shape.dimension()) +
                       "-map: set volume to " + (current->dimension() == 3 ? "true" : "false"));
append_map(*current, shape);
