#pragma once
// Internal: the neighbour pairs of clusters, computed by a data-parallel scan of the darts and a
// counting sort (Clusters::rebuild_neighbours runs it after every topological change).

#include <vector>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap::clusters_detail {

/// Every pair {A, B}, A < B, of clusters holding two cells sewn along alpha_d (d = the clusters'
/// cell dimension, numbered in `map`), sorted and unique, into `pairs`; and into `links`, per pair,
/// how many (link, cluster of one end, cluster of the other end) triples make it one (links counted
/// once each, from their smaller dart).
void sorted_neighbour_pairs(const GMap& map, const Clusters& clusters,
                            std::vector<ClusterPair>& pairs, std::vector<std::uint32_t>& links);

}  // namespace morphomap::clusters_detail
