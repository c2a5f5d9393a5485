#include "SharedCells.generated.hpp"

#include "morphomap/clusters/shared_cells.hpp"

namespace morphomap_pack_core {

class SharedCells final : public SharedCellsBase {
 public:
  // wanted_ and the scratch are refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<ClusterPair> wanted_;  // cluster pairs of the sensed point pairs, sorted
  SharedCellsScratch scratch_;       // reused every frame
};

void SharedCells::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.cells.dimension = static_cast<unsigned>(param.dimension);
  out.cells.darts.clear();
  if (clusters().empty()) return;
  const unsigned d = clusters().cell_dimension();
  if (d == 0 || static_cast<unsigned>(param.dimension) + 1 != d)
    throw ComponentError("dimension " + std::to_string(param.dimension) + ": the clusters hold " +
                         std::to_string(d) + "-cells, so the shared cells are of dimension " +
                         std::to_string(d == 0 ? 0 : d - 1));
  wanted_.clear();
  for (const PointPair& p : in.pairs)
    for (const std::uint32_t a : clusters().clusters_of_point(p.a))
      for (const std::uint32_t b : clusters().clusters_of_point(p.b))
        if (a != b) wanted_.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  std::sort(wanted_.begin(), wanted_.end());
  wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
  // called on quiet frames too: it keeps its view of the map current
  shared_cells(gmap(), clusters(), wanted_, out.cells.darts, scratch_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::SharedCells)
