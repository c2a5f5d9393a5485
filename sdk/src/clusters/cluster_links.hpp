#pragma once
// The links between two clusters, walked from the cells of the smaller one (ties: the first), one
// dart per cell from a CellDarts table: what the neighbour update and the shared-cell selection
// both need after a tear, without a scan of the map.

#include <cstdint>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::clusters_detail {

/// Calls f(x) for every dart x of a cell of one of clusters a and b that alpha_d (d the clusters'
/// cell dimension) sews to a cell of the other; f returns false to stop. False when stopped.
template <class F>
bool foreach_link_between(const GMap& map, const Clusters& clusters, const CellDarts& darts,
                          std::uint32_t a, std::uint32_t b, F&& f) {
  const unsigned d = clusters.cell_dimension();
  const OrbitMask mask = cell_mask(map.dimension(), d);
  const bool a_smaller = clusters.cells(a).size() <= clusters.cells(b).size();
  const std::uint32_t from = a_smaller ? a : b, to = a_smaller ? b : a;
  bool going = true;
  for (const std::uint32_t c : clusters.cells(from)) {
    const Dart start = darts.dart_of(map, c);
    if (start == kNoDart) continue;
    foreach_dart_of_orbit(map, start, mask, [&](Dart x) {
      const Dart y = map.alpha(d, x);
      if (y != x && clusters.cluster_has_cell(to, map.cell_id(d, y))) going = f(x);
      return going;
    });
    if (!going) return false;
  }
  return true;
}

}  // namespace morphomap::clusters_detail
