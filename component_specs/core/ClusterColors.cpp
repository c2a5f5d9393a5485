#include "ClusterColors.generated.hpp"

#include <algorithm>

#include "morphomap/geometry/palette.hpp"
#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap_pack_core {

class ClusterColors final : public ClusterColorsBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  std::uint32_t colour_cluster(std::uint32_t cell, By by, std::uint32_t unclustered) const;
};

// The cluster whose colour the cell takes: the lowest-numbered holding it, or (owner) the one it
// weighs most in, the lowest-numbered of those tied.
std::uint32_t ClusterColors::colour_cluster(std::uint32_t cell, By by,
                                            std::uint32_t unclustered) const {
  const auto of = clusters().clusters_of_cell(cell);
  if (of.empty()) return unclustered;
  const auto weights = clusters().weights_of_cell(cell);
  if (by != By::owner || weights.size() != of.size())
    return *std::min_element(of.begin(), of.end());
  std::size_t best = 0;
  for (std::size_t k = 1; k < of.size(); ++k)
    if (weights[k] > weights[best]) best = k;  // ascending clusters: ties keep the lowest
  return of[best];
}

void ClusterColors::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  if (gmap().dimension() < 2)
    throw ComponentError("a " + std::to_string(gmap().dimension()) +
                         "-map has no faces to colour (2-maps and 3-maps only)");
  auto color = gmap().has_attribute(2, kColorAttribute)
                   ? gmap().attribute<glm::vec3>(2, kColorAttribute)
                   : gmap().add_attribute<glm::vec3>(2, kColorAttribute);
  const unsigned dim = clusters().cell_dimension();
  const bool by_cluster = param.by != By::component && !clusters().empty() && dim >= 1 &&
                          dim <= gmap().dimension() && gmap().has_cell_ids(dim);
  if (by_cluster) {
    const auto unclustered = static_cast<std::uint32_t>(clusters().size());
    foreach_cell(gmap(), 2, [&](Dart d) {
      color[d] = palette_color(colour_cluster(gmap().cell_id(dim, d), param.by, unclustered));
    });
  } else {
    std::uint32_t component = 0;
    foreach_cell(gmap(), gmap().dimension() + 1, [&](Dart root) {
      const glm::vec3 c = palette_color(component++);
      foreach_dart_of_cell(gmap(), gmap().dimension() + 1, root, [&](Dart d) { color[d] = c; });
    });
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ClusterColors)
