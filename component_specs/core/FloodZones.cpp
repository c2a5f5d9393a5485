#include "FloodZones.generated.hpp"

#include <cmath>

#include "morphomap/clusters/zones.hpp"
#include "morphomap/motion/rest_check.hpp"

namespace morphomap_pack_core {

class FloodZones final : public FloodZonesBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  void check_points_over_map(const Params& param, const FrameView& points, long long f);
};

// The mistake this catches: a grid builder starts at the origin, a cache from Blender is centred
// on it; zones made anyway tear the wrong cloth, silently.
void FloodZones::check_points_over_map(const Params& param, const FrameView& points, long long f) {
  if (param.allow_offset || !gmap().has_attribute(kVertex, kPositionAttribute)) return;
  morphomap::PositionBox map_box, point_box;
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_cell(gmap(), kVertex, [&](Dart v) { map_box.add(glm::dvec3(position[v])); });
  for (std::uint32_t p = 0; p < points.size(); ++p) point_box.add(glm::dvec3(points[p]));
  const std::string off = morphomap::points_off_the_map(map_box, point_box, param.tolerance);
  if (off.empty()) return;
  throw InputMismatchError(
      "the motion's frame " + std::to_string(f) + " is not over the map at rest: " + off +
      ". Build the map where the motion is (a grid builder's origin, a mesh exported from the "
      "same object), or set allow_offset to make zones anyway (--set INSTANCE.allow_offset=true)");
}

void FloodZones::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim = clustered_cell_dimension(gmap(), param.dimension);
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  if (points.empty()) throw ComponentError("the motion has no points to make zones of");
  check_points_over_map(param, points, f);
  ZoneOptions options;
  options.dimension = dim;
  options.falloff =
      param.falloff == Falloff::geometric ? ZoneFalloff::geometric : ZoneFalloff::topological;
  if (param.zone_size > 0) {
    options.zone_size = static_cast<std::size_t>(param.zone_size);
  } else {
    const double cells = static_cast<double>(count_cells(gmap(), dim));
    options.zone_size = static_cast<std::size_t>(
        std::max(1.0, std::round(param.overlap * cells / static_cast<double>(points.size()))));
  }
  try {
    flood_zones(gmap(), points, options, clusters());
  } catch (const std::invalid_argument& e) {
    throw ComponentError(e.what());
  }
  out.zone_size = static_cast<std::int64_t>(options.zone_size);
  neighbour_point_pairs(clusters(), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::FloodZones)
