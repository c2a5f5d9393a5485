#include "UpdateZones.generated.hpp"

#include "morphomap/clusters/zones.hpp"

namespace morphomap_pack_core {

class UpdateZones final : public UpdateZonesBase {
 public:
  // The updater's journal mark and scratch are a cache: a fresh instance prunes every zone once
  // and gets the same clusters.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::ZoneUpdate update_;
};

void UpdateZones::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.dropped = 0;
  if (clusters().empty()) return;
  // nothing created and nothing new since the last run: nothing to do (the first run, on frame 0,
  // walks every zone once, so that tearing frames walk only the zones they tear)
  if (in.created.darts.empty() && update_.up_to_date(gmap(), clusters())) return;
  out.dropped = static_cast<std::int64_t>(update_.apply(gmap(), clusters()));
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::UpdateZones)
