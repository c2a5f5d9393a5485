#include "UpdateZones.generated.hpp"

#include "morphomap/clusters/zones.hpp"

namespace morphomap_pack_core {

class UpdateZones final : public UpdateZonesBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void UpdateZones::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.dropped = 0;
  if (in.created.darts.empty() || clusters().empty()) return;
  clusters().adopt_split_cells(gmap());
  out.dropped = static_cast<std::int64_t>(prune_detached_zone_cells(gmap(), clusters()));
  clusters().rebuild_neighbours(gmap());
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::UpdateZones)
