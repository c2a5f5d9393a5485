#include "SplitVolume.generated.hpp"

#include "morphomap/topology/split.hpp"

namespace morphomap_pack_core {

class SplitVolume final : public SplitVolumeBase {
 public:
  // volume_existed_ is scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<std::uint8_t> volume_existed_;  // per volume id: in use before the batch
};

void SplitVolume::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.faces.dimension = kFace;
  out.faces.darts.clear();
  out.volumes.dimension = kVolume;
  out.volumes.darts.clear();
  if (gmap().dimension() != 3)
    throw ComponentError("volumes are split in 3-maps; this map has dimension " +
                         std::to_string(gmap().dimension()));
  if (in.loops.empty()) return;
  const std::size_t length =
      param.loop_length > 0 ? static_cast<std::size_t>(param.loop_length) : in.loops.size();
  if (in.loops.size() % length != 0)
    throw ComponentError("loops holds " + std::to_string(in.loops.size()) +
                         " darts, not a multiple of loop_length " + std::to_string(length));
  gmap().enable_cell_ids(kVolume);
  volume_existed_.assign(gmap().cell_id_capacity(kVolume), 0);
  foreach_cell(gmap(), kVolume, [&](Dart x) { volume_existed_[gmap().cell_id(kVolume, x)] = 1; });
  const std::span<const Dart> all(in.loops);
  for (std::size_t i = 0; i < all.size(); i += length) {
    try {
      out.faces.darts.push_back(split_volume(gmap(), all.subspan(i, length)).face.dart);
    } catch (const TopologyError& e) {
      throw ComponentError("loop " + std::to_string(i / length) + ": " + e.what());
    }
  }
  volume_existed_.resize(gmap().cell_id_capacity(kVolume), 0);
  foreach_cell(gmap(), kVolume, [&](Dart x) {
    const std::uint32_t c = gmap().cell_id(kVolume, x);
    if (volume_existed_[c]) return;
    volume_existed_[c] = 1;
    out.volumes.darts.push_back(x);
  });
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::SplitVolume)
