// @helpers
#include <memory>

#include "morphomap/clusters/shared_cells.hpp"

// @members
std::vector<morphomap::ClusterPair> wanted_;  // cluster pairs of the sensed point pairs, sorted
// a morphomap::SharedCellsScratch (declared in the snippet's file only), reused every frame
std::shared_ptr<void> scratch_;

// @process
out.cells.dimension = static_cast<unsigned>(param.dimension);
out.cells.darts.clear();
if (clusters.empty()) return;
const unsigned d = clusters.cell_dimension();
if (d == 0 || static_cast<unsigned>(param.dimension) + 1 != d)
  throw ComponentError("dimension " + std::to_string(param.dimension) + ": the clusters hold " +
                       std::to_string(d) + "-cells, so the shared cells are of dimension " +
                       std::to_string(d == 0 ? 0 : d - 1));
wanted_.clear();
for (const PointPair& p : in.pairs)
  for (const std::uint32_t a : clusters.clusters_of_point(p.a))
    for (const std::uint32_t b : clusters.clusters_of_point(p.b))
      if (a != b) wanted_.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
std::sort(wanted_.begin(), wanted_.end());
wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
// called on quiet frames too: it keeps its view of the map current
if (!scratch_) scratch_ = std::make_shared<SharedCellsScratch>();
shared_cells(gmap, clusters, wanted_, out.cells.darts,
             *static_cast<SharedCellsScratch*>(scratch_.get()));

// @stateless
// wanted_ and the scratch are refilled by every run.
