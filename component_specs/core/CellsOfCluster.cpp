#include "CellsOfCluster.generated.hpp"

namespace morphomap_pack_core {

class CellsOfCluster final : public CellsOfClusterBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<std::uint8_t> chosen_;  // per cell id of the clusters' dimension: in a named cluster
  std::vector<std::uint8_t> reported_;  // per cell id of the output dimension: already output
};

void CellsOfCluster::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.cells.darts.clear();
  const unsigned cd = clusters().cell_dimension();
  const unsigned dim = param.dimension < 0 ? cd : static_cast<unsigned>(param.dimension);
  if (dim > gmap().dimension())
    throw ComponentError("dimension " + std::to_string(dim) + " is above the map's dimension, " +
                         std::to_string(gmap().dimension()));
  out.cells.dimension = dim;
  const auto named = [&](std::int64_t k) {
    if (clusters().empty())
      throw ComponentError("cluster " + std::to_string(k) +
                           " does not exist: there are no clusters (put a global clusterer in "
                           "initial_clustering)");
    if (k < 0 || static_cast<std::uint64_t>(k) >= clusters().size())
      throw ComponentError("cluster " + std::to_string(k) + " does not exist: there are " +
                           std::to_string(clusters().size()) + " clusters (0.." +
                           std::to_string(clusters().size() - 1) + ")");
    return static_cast<std::size_t>(k);
  };
  if (in.clusters.empty() && param.cluster < 0) return;
  if (!gmap().has_cell_ids(cd))
    throw ComponentError("the clusters' cells (dimension " + std::to_string(cd) +
                         ") are not numbered in the map: run a global clusterer first");
  chosen_.assign(gmap().cell_id_capacity(cd), 0);
  const auto choose = [&](std::size_t k) {
    for (const std::uint32_t c : clusters().cells(k))
      if (c < chosen_.size()) chosen_[c] = 1;
  };
  for (const std::int64_t k : in.clusters) choose(named(k));
  if (param.cluster >= 0) choose(named(param.cluster));
  // one pass over the darts: each output cell is reported by its smallest dart that lies in a
  // chosen cell, so the output is in ascending dart order and the same from run to run
  gmap().enable_cell_ids(dim);
  reported_.assign(gmap().cell_id_capacity(dim), 0);
  const std::size_t n = gmap().capacity();
  for (Dart x = 0; x < n; ++x) {
    if (!gmap().is_alive(x) || !chosen_[gmap().cell_id(cd, x)]) continue;
    const std::uint32_t c = gmap().cell_id(dim, x);
    if (reported_[c]) continue;
    reported_[c] = 1;
    out.cells.darts.push_back(x);
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::CellsOfCluster)
