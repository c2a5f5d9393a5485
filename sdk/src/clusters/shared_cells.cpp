#include "morphomap/clusters/shared_cells.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kChunk = 65536;
}  // namespace

void shared_cells(GMap& map, const Clusters& clusters, std::span<const ClusterPair> wanted,
                  std::vector<Dart>& cells, SharedCellsScratch& scratch) {
  cells.clear();
  const unsigned d = clusters.cell_dimension();
  if (wanted.empty() || d == 0 || d > map.dimension()) return;
  const unsigned k = d - 1;
  map.enable_cell_ids(k);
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
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  scratch.chunk_darts.resize(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        auto& out = scratch.chunk_darts[c];
                        out.clear();
                        const std::size_t end = std::min(n, (c + 1) * kChunk);
                        for (std::size_t i = c * kChunk; i < end; ++i) {
                          const auto x = static_cast<Dart>(i);
                          if (!m.is_alive(x)) continue;
                          const Dart y = m.alpha(d, x);
                          if (y == x || !in_wanted_cluster(m.cell_id(d, x)) || !shared(x, y))
                            continue;
                          // every dart of the cell sewn along alpha_d joins the same two cells:
                          // report the cell at its smallest such dart only
                          bool smallest = true;
                          foreach_dart_of_cell(m, k, x, [&](Dart z) {
                            if (z < x && !m.is_free(d, z)) smallest = false;
                            return smallest;
                          });
                          if (smallest) out.push_back(x);
                        }
                      }
                    });
  for (const auto& part : scratch.chunk_darts) cells.insert(cells.end(), part.begin(), part.end());
}

}  // namespace morphomap
