#include "morphomap/clusters/shared_cells.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cluster_links.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kSharedChunk = 65536;

/// The smallest dart of x's (d-1)-cell that alpha_d sews: where the cell is reported.
Dart smallest_sewn_dart(const GMap& m, unsigned d, Dart x) {
  Dart smallest = x;
  foreach_dart_of_cell(m, d - 1, x, [&](Dart z) {
    if (z < smallest && !m.is_free(d, z)) smallest = z;
  });
  return smallest;
}

// Few cells to look at: walk the cells of the smaller cluster of each wanted pair from one dart
// per cell, instead of scanning the map. Same cells, same order as the scan.
void shared_cells_from_clusters(const GMap& m, const Clusters& clusters,
                                std::span<const ClusterPair> wanted, std::vector<Dart>& cells,
                                SharedCellsScratch& scratch) {
  const unsigned d = clusters.cell_dimension();
  for (const ClusterPair& p : wanted) {
    if (p.a >= clusters.size() || p.b >= clusters.size()) continue;
    clusters_detail::foreach_link_between(m, clusters, scratch.cell_darts, p.a, p.b, [&](Dart x) {
      cells.push_back(smallest_sewn_dart(m, d, x));
      return true;
    });
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}
}  // namespace

void shared_cells(GMap& map, const Clusters& clusters, std::span<const ClusterPair> wanted,
                  std::vector<Dart>& cells, SharedCellsScratch& scratch) {
  cells.clear();
  const unsigned d = clusters.cell_dimension();
  if (d == 0 || d > map.dimension()) return;
  const unsigned k = d - 1;
  map.enable_cell_ids(k);
  // kept up to date on quiet frames too, so that a frame that tears reads only its own changes
  if (map.has_cell_ids(d)) scratch.cell_darts.sync(map, d);
  if (wanted.empty()) return;
  std::size_t walk = 0;
  for (const ClusterPair& p : wanted)
    if (p.a < clusters.size() && p.b < clusters.size())
      walk += std::min(clusters.cells(p.a).size(), clusters.cells(p.b).size());
  if (walk * 4 <= clusters.cell_memberships()) {
    shared_cells_from_clusters(map, clusters, wanted, cells, scratch);
    return;
  }
  // a dart can only be on a shared cell when its own cell is in a wanted cluster: one byte read
  // rejects almost every dart
  scratch.wanted_cluster.assign(clusters.size(), 0);
  for (const ClusterPair& p : wanted) {
    if (p.a < clusters.size()) scratch.wanted_cluster[p.a] = 1;
    if (p.b < clusters.size()) scratch.wanted_cluster[p.b] = 1;
  }
  const auto in_wanted_cluster = [&](std::uint32_t cell) {
    for (const std::uint32_t a : clusters.clusters_of_cell(cell))
      if (scratch.wanted_cluster[a]) return true;
    return false;
  };
  const auto shared = [&](Dart x, Dart y) {
    for (const std::uint32_t a : clusters.clusters_of_cell(map.cell_id(d, x)))
      for (const std::uint32_t b : clusters.clusters_of_cell(map.cell_id(d, y)))
        if (a != b && std::binary_search(wanted.begin(), wanted.end(),
                                         a < b ? ClusterPair{a, b} : ClusterPair{b, a}))
          return true;
    return false;
  };
  const GMap& m = map;
  const std::size_t n = m.capacity();
  const std::size_t chunks = (n + kSharedChunk - 1) / kSharedChunk;
  scratch.chunk_darts.resize(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        auto& out = scratch.chunk_darts[c];
                        out.clear();
                        const std::size_t end = std::min(n, (c + 1) * kSharedChunk);
                        for (std::size_t i = c * kSharedChunk; i < end; ++i) {
                          const auto x = static_cast<Dart>(i);
                          if (!m.is_alive(x)) continue;
                          const Dart y = m.alpha(d, x);
                          if (y == x || !in_wanted_cluster(m.cell_id(d, x)) || !shared(x, y))
                            continue;
                          // reported at its smallest dart sewn along alpha_d, which may lie on a
                          // pair not asked for when the cell joins more than two (d < n)
                          out.push_back(smallest_sewn_dart(m, d, x));
                        }
                      }
                    });
  for (const auto& part : scratch.chunk_darts) cells.insert(cells.end(), part.begin(), part.end());
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

}  // namespace morphomap
