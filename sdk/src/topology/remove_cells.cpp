#include "morphomap/topology/remove_cells.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "morphomap/topology/marker.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

RemovedCells remove_cells(GMap& map, unsigned dim, std::span<const Dart> cells) {
  const unsigned n = map.dimension();
  if (dim > n)
    throw TopologyError("remove_cells: a " + std::to_string(n) + "-map has no " +
                        std::to_string(dim) + "-cells");
  for (const Dart d : cells)
    if (!map.is_alive(d))
      throw TopologyError("remove_cells: dart " + std::to_string(d) + " is not a live dart");
  // every dart of every cell, marked, with one dart per distinct cell
  const OrbitMask mask = cell_mask(n, dim);
  DartMarker doomed(map);
  std::vector<Dart> firsts;
  std::vector<std::pair<Dart, std::uint32_t>> owner;  // (dart, index of its cell in firsts)
  for (const Dart d : cells) {
    if (doomed.is_marked(d)) continue;
    const auto cell = static_cast<std::uint32_t>(firsts.size());
    firsts.push_back(d);
    foreach_dart_of_orbit(map, d, mask, [&](Dart x) {
      doomed.mark(x);
      owner.emplace_back(x, cell);
    });
  }
  std::sort(owner.begin(), owner.end());
  const auto cell_of = [&](Dart x) {
    const auto it =
        std::lower_bound(owner.begin(), owner.end(), std::make_pair(x, std::uint32_t{0}));
    return it != owner.end() && it->first == x ? it->second : ~std::uint32_t{0};
  };
  // cut every alpha_dim link that leaves a cell, to a removed neighbour too: the darts of an
  // orbit of sew_mask(dim) are all linked the same way (inside their cell or out), one unsew each
  RemovedCells removed;
  for (const auto& [x, cell] : owner) {
    if (map.is_free(dim, x) || cell_of(map.alpha(dim, x)) == cell) continue;
    const auto splits = map.unsew(dim, x);
    removed.splits.insert(removed.splits.end(), splits.begin(), splits.end());
  }
  // each cell is now a connected component of its own
  removed.cells = firsts.size();
  removed.darts = owner.size();
  for (const Dart d : firsts) map.remove_connected_component(d);
  return removed;
}

}  // namespace morphomap
