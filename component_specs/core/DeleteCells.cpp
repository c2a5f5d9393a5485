#include "DeleteCells.generated.hpp"

#include "morphomap/clusters/prune.hpp"
#include "morphomap/topology/cell_changes.hpp"
#include "morphomap/topology/remove_cells.hpp"

namespace morphomap_pack_core {

class DeleteCells final : public DeleteCellsBase {
 public:
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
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
  gmap().enable_cell_ids(k);  // so that the kernel reports the k-cells it splits
  const RemovedCells removed = remove_cells(gmap(), dim, in.cells.darts);
  out.removed = static_cast<std::int64_t>(removed.cells);
  // removal freed cell ids: drop them from the clusters before anything can recycle them
  prune_dead_cells(clusters(), gmap());
  // the cells that are new (split off) or that lost darts and remain, each by its smallest dart
  cells_of_splits(gmap(), k, removed.splits, SplitPieces::all, out.created.darts);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::DeleteCells)
