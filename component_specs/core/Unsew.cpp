#include "Unsew.generated.hpp"

#include <algorithm>

namespace morphomap_pack_core {

class Unsew final : public UnsewBase {
 public:
  // existed_, touched_ and created_ are scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<std::uint8_t> existed_;  // per cell id of created_dimension: in use before the batch
  std::vector<morphomap::Dart> touched_, created_;  // darts of the unsewn links; created cells
};

void Unsew::execute(const Params& param, const Inlets& in, Outlets& out) {
  const auto i = static_cast<unsigned>(param.alpha);
  const auto k = static_cast<unsigned>(param.created_dimension);
  if (i > gmap().dimension() || k > gmap().dimension())
    throw ComponentError("alpha " + std::to_string(i) + " and created_dimension " +
                         std::to_string(k) + " must be at most the map's dimension, " +
                         std::to_string(gmap().dimension()));
  out.created.dimension = k;
  out.created.darts.clear();
  out.unsewn.clear();
  if (in.cells.darts.empty()) return;
  gmap().enable_cell_ids(k);
  const std::size_t ids_before = gmap().cell_id_capacity(k);
  if (gmap().cell_id_count(k) == ids_before) {
    // No recycled id to hand out: every cell the batch creates gets an id >= ids_before, and each
    // piece of a split cell holds a dart of an unsewn link, so only those darts are looked at.
    touched_.clear();
    for (const Dart x : in.cells.darts) {
      if (!gmap().is_alive(x))
        throw ComponentError("dart " + std::to_string(x) + " is not in the map");
      if (gmap().is_free(i, x)) continue;
      foreach_dart_of_orbit(gmap(), x, gmap().sew_mask(i), [&](Dart y) {
        touched_.push_back(y);
        touched_.push_back(gmap().alpha(i, y));
      });
      gmap().unsew(i, x);
      out.unsewn.push_back(x);
    }
    created_.clear();
    existed_.assign(gmap().cell_id_capacity(k) - ids_before, 0);  // here: new ids already walked
    for (const Dart y : touched_) {
      const std::uint32_t c = gmap().cell_id(k, y);
      if (c < ids_before || existed_[c - ids_before]) continue;
      existed_[c - ids_before] = 1;
      Dart smallest = y;
      foreach_dart_of_cell(gmap(), k, y, [&](Dart z) { smallest = std::min(smallest, z); });
      created_.push_back(smallest);
    }
    std::sort(created_.begin(), created_.end());
    created_.erase(std::unique(created_.begin(), created_.end()), created_.end());
    out.created.darts.assign(created_.begin(), created_.end());
    return;
  }
  // otherwise: which ids were in use, by a scan before and after the batch
  existed_.assign(ids_before, 0);
  const std::size_t before = gmap().capacity();
  for (Dart x = 0; x < before; ++x)
    if (gmap().is_alive(x)) existed_[gmap().cell_id(k, x)] = 1;
  for (const Dart x : in.cells.darts) {
    if (!gmap().is_alive(x))
      throw ComponentError("dart " + std::to_string(x) + " is not in the map");
    if (gmap().is_free(i, x)) continue;
    gmap().unsew(i, x);
    out.unsewn.push_back(x);
  }
  if (out.unsewn.empty()) return;
  existed_.resize(gmap().cell_id_capacity(k), 0);
  const std::size_t n = gmap().capacity();
  for (Dart x = 0; x < n; ++x) {
    if (!gmap().is_alive(x)) continue;
    const std::uint32_t c = gmap().cell_id(k, x);
    if (existed_[c]) continue;
    existed_[c] = 1;  // reported: its smallest dart
    out.created.darts.push_back(x);
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Unsew)
