#pragma once
// Internal: the neighbour pairs of clusters, computed by a data-parallel scan of the darts and a
// counting sort (Clusters::rebuild_neighbours runs it after every topological change).

#include <vector>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap::clusters_detail {

/// Every pair {A, B}, A < B, of clusters holding two cells sewn along alpha_d (d = the clusters'
/// cell dimension, numbered in `map`), sorted and unique, into `pairs`.
void sorted_neighbour_pairs(const GMap& map, const Clusters& clusters,
                            std::vector<ClusterPair>& pairs);

}  // namespace morphomap::clusters_detail
