#include "FloodZones.generated.hpp"

#include <cmath>

#include "morphomap/clusters/zones.hpp"

namespace morphomap_pack_core {

class FloodZones final : public FloodZonesBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void FloodZones::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim = clustered_cell_dimension(gmap(), param.dimension);
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  if (points.empty()) throw ComponentError("the motion has no points to make zones of");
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
