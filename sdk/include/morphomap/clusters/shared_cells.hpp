#pragma once
// The cells shared by pairs of clusters: what a cell selector does every frame after a sensor
// named the cluster pairs to separate. Few pairs (a frame that tears a little) are answered from
// the cells of their clusters, one dart per cell kept from the map's change journal; many by a
// data-parallel scan of the darts. Both give the same cells in the same order.

#include <cstdint>
#include <span>
#include <vector>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// Scratch kept by the caller from frame to frame.
struct SharedCellsScratch {
  std::vector<std::uint8_t> wanted_cluster;  // per cluster: in some wanted pair
  std::vector<std::vector<Dart>> chunk_darts;
  CellDarts cell_darts;  // of the clusters' cell dimension
};

/// Into `cells` (cleared first), one dart of every (d-1)-cell through which alpha_d sews a cell of
/// cluster A to a cell of cluster B for a pair {A, B} of `wanted` (sorted, unique, a < b), d the
/// clusters' cell dimension: the smallest dart of the cell sewn along alpha_d, in ascending order.
/// The output is the same with any number of threads (the scan's fixed chunks answer alone).
/// Enables the cell ids of dimension d - 1.
void shared_cells(GMap& map, const Clusters& clusters, std::span<const ClusterPair> wanted,
                  std::vector<Dart>& cells, SharedCellsScratch& scratch);

}  // namespace morphomap
