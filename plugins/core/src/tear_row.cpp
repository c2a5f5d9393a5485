#include "components.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap::core {

ComponentSpec TearRow::spec() {
  return ComponentSpecBuilder("TearRow", Family::topological_modifier)
      .doc("Unsews alpha_2 along the horizontal row of edges above quad row `row` of a grid built by "
           "core.QuadGrid, from x = 0, `edges_per_frame` edges a frame from `start_frame` on.")
      .param_int("row", 0, 0, {}, "the tear runs between quad rows `row` and `row` + 1")
      .param_int("grid_width", 32, 1, {}, "width of the grid, in quads")
      .param_int("start_frame", 0, {}, {}, "first frame that tears")
      .param_int("edges_per_frame", 1, 0, {}, "edges torn each frame")
      .reads(kStateFrame)
      .writes(kStateGMap);
}

void TearRow::process(Context& context) {
  GMap& m = context.gmap();
  const auto width = context.param_int("grid_width");
  const auto row = context.param_int("row");
  if (context.frame().current < context.param_int("start_frame")) return;
  const auto target = std::min<long long>(width, torn_ + context.param_int("edges_per_frame"));
  const auto quads = static_cast<long long>(m.capacity() / 8);
  if ((row + 2) * width > quads)
    throw ComponentError("row " + std::to_string(row) + " has no row above it in a grid of " + std::to_string(quads) +
                         " quads that is " + std::to_string(width) + " wide");
  for (; torn_ < target; ++torn_) {
    const auto top_edge_dart = static_cast<Dart>(8 * (row * width + torn_) + 4);  // edge 2 of the quad
    if (!m.is_free(2, top_edge_dart)) m.unsew(2, top_edge_dart);
  }
}

}  // namespace morphomap::core
