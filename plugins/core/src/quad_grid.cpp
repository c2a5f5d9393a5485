#include "components.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap::core {

ComponentSpec QuadGrid::spec() {
  return ComponentSpecBuilder("QuadGrid", Family::io)
      .doc("A width x height grid of quads (a 2-map) with vertex positions, in the z = 0 plane.")
      .param_int("width", 32, 1, 100000, "quads along x")
      .param_int("height", 32, 1, 100000, "quads along y")
      .param_real("cell_size", 1.0, 1e-9, {}, "edge length of a quad")
      .writes(kStateGMap);
}

void QuadGrid::process(Context& context) {
  QuadGridOptions o;
  o.width = static_cast<unsigned>(context.param_int("width"));
  o.height = static_cast<unsigned>(context.param_int("height"));
  const auto size = static_cast<float>(context.param_real("cell_size"));
  o.cell_size = {size, size, 0.0f};
  context.set_gmap(make_quad_grid(o));
}

}  // namespace morphomap::core
