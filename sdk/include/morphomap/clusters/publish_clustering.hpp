#pragma once
// What every global clusterer ends with, once it has decided who holds what.

#include <cstdint>
#include <vector>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/component/ports.hpp"

namespace morphomap {

class GMap;

/// Makes a new clustering the state: `clusters` takes the memberships (Clusters::assign: cluster k
/// has points[point_offsets[k], point_offsets[k+1]) and cells, cell ids of dimension
/// `cell_dimension`, likewise), binds them to `map` (each cell its own origin), rebuilds their
/// neighbours and writes the point pairs of neighbouring clusters to `neighbour_pairs` (the
/// outlet global clusterers offer sensors).
void publish_clustering(Clusters& clusters, GMap& map, unsigned cell_dimension,
                        std::vector<std::uint32_t> point_offsets, std::vector<std::uint32_t> points,
                        std::vector<std::uint32_t> cell_offsets, std::vector<std::uint32_t> cells,
                        std::vector<PointPair>& neighbour_pairs);

}  // namespace morphomap
