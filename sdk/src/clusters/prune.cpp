#include "morphomap/clusters/prune.hpp"

#include <cstdint>
#include <utility>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

std::size_t prune_dead_cells(Clusters& clusters, GMap& map) {
  const unsigned d = clusters.cell_dimension();
  if (clusters.empty() || d > map.dimension() || !map.has_cell_ids(d)) return 0;
  std::vector<std::uint8_t> live(map.cell_id_capacity(d), 0);
  const std::size_t n = map.capacity();
  for (Dart x = 0; x < n; ++x)
    if (map.is_alive(x)) live[map.cell_id(d, x)] = 1;
  const auto alive = [&](std::uint32_t c) { return c < live.size() && live[c]; };
  std::size_t dead = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k)
    for (const std::uint32_t c : clusters.cells(k)) dead += !alive(c);
  if (dead == 0) return 0;
  const bool weighted = clusters.has_cell_weights();
  std::vector<std::uint32_t> point_offsets{0}, points, cell_offsets{0}, cells;
  std::vector<float> weights;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const auto mine = clusters.cells(k);
    const auto mine_weights = clusters.cell_weights(k);
    for (std::size_t j = 0; j < mine.size(); ++j) {
      if (!alive(mine[j])) continue;
      cells.push_back(mine[j]);
      if (weighted) weights.push_back(mine_weights[j]);
    }
    const auto pts = clusters.points(k);
    points.insert(points.end(), pts.begin(), pts.end());
    point_offsets.push_back(static_cast<std::uint32_t>(points.size()));
    cell_offsets.push_back(static_cast<std::uint32_t>(cells.size()));
  }
  clusters.assign(d, std::move(point_offsets), std::move(points), std::move(cell_offsets),
                  std::move(cells));
  if (weighted && !weights.empty()) clusters.set_cell_weights(std::move(weights));
  clusters.rebuild_neighbours(map);
  return dead;
}

}  // namespace morphomap
