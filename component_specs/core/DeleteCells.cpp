#include "DeleteCells.generated.hpp"

#include "morphomap/clusters/prune.hpp"
#include "morphomap/topology/remove_cells.hpp"

namespace morphomap_pack_core {

class DeleteCells final : public DeleteCellsBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  // per cell id of created_dimension: 1 in use before the batch, 2 also held a deleted dart
  std::vector<std::uint8_t> before_;
  std::vector<std::uint8_t> reported_;
};

void DeleteCells::execute(const Params& param, const Inlets& in, Outlets& out) {
  const auto k = static_cast<unsigned>(param.created_dimension);
  const unsigned dim = in.cells.dimension;
  if (dim > gmap().dimension() || k > gmap().dimension())
    throw ComponentError("the cells' dimension " + std::to_string(dim) + " and created_dimension " +
                         std::to_string(k) + " must be at most the map's dimension, " +
                         std::to_string(gmap().dimension()));
  out.created.dimension = k;
  out.created.darts.clear();
  out.removed = 0;
  if (in.cells.darts.empty()) return;
  for (const Dart x : in.cells.darts)
    if (!gmap().is_alive(x))
      throw ComponentError("dart " + std::to_string(x) + " is not in the map");
  gmap().enable_cell_ids(k);
  before_.assign(gmap().cell_id_capacity(k), 0);
  const std::size_t capacity = gmap().capacity();
  for (Dart x = 0; x < capacity; ++x)
    if (gmap().is_alive(x)) before_[gmap().cell_id(k, x)] = 1;
  const OrbitMask doomed = cell_mask(gmap().dimension(), dim);
  for (const Dart d : in.cells.darts)
    foreach_dart_of_orbit(gmap(), d, doomed, [&](Dart x) { before_[gmap().cell_id(k, x)] = 2; });
  const RemovedCells removed = remove_cells(gmap(), dim, in.cells.darts);
  out.removed = static_cast<std::int64_t>(removed.cells);
  // removal freed cell ids: drop them from the clusters before anything can recycle them
  prune_dead_cells(clusters(), gmap());
  // the cells that are new (split off) or that lost darts and remain, each by its smallest dart
  before_.resize(gmap().cell_id_capacity(k), 0);
  reported_.assign(before_.size(), 0);
  const std::size_t n = gmap().capacity();
  for (Dart x = 0; x < n; ++x) {
    if (!gmap().is_alive(x)) continue;
    const std::uint32_t c = gmap().cell_id(k, x);
    if (before_[c] == 1 || reported_[c]) continue;
    reported_[c] = 1;
    out.created.darts.push_back(x);
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::DeleteCells)
