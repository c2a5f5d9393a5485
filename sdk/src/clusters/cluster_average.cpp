#include "morphomap/clusters/cluster_average.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kGrain = 4096;

bool same_events(const TopologyEvents& a, const TopologyEvents& b) {
  return a.sews == b.sews && a.unsews == b.unsews && a.removed_darts == b.removed_darts;
}
}  // namespace

std::span<const Dart> ClusterAverageCache::vertex_darts(const GMap& map) {
  if (map_ == &map && capacity_ == map.capacity() && same_events(events_, map.events()) &&
      vertex_darts_.size() == map.cell_id_capacity(kVertex))
    return vertex_darts_;
  const std::size_t cells = map.cell_id_capacity(kVertex);
  const std::size_t darts = map.capacity();
  vertex_darts_.resize(cells);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::fill(vertex_darts_.begin() + static_cast<std::ptrdiff_t>(r.begin()),
                                vertex_darts_.begin() + static_cast<std::ptrdiff_t>(r.end()),
                                kNoDart);
                    });
  // the minimum is the same whatever order the threads write in
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, darts, kGrain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const auto x = static_cast<Dart>(i);
          if (!map.is_alive(x)) continue;
          std::atomic_ref<Dart> slot(vertex_darts_[map.cell_id(kVertex, x)]);
          Dart seen = slot.load(std::memory_order_relaxed);
          while (x < seen && !slot.compare_exchange_weak(seen, x, std::memory_order_relaxed)) {
          }
        }
      });
  map_ = &map;
  capacity_ = darts;
  events_ = map.events();
  return vertex_darts_;
}

void cluster_average_positions(const GMap& map, const Clusters& clusters, const FrameView& now,
                               const FrameView& then, std::span<const glm::vec3> rest,
                               std::span<glm::vec3> positions, ClusterAverageCache& cache) {
  const unsigned d = clusters.cell_dimension();
  const std::uint32_t n = std::min(now.size(), then.size());
  auto& displacement = cache.displacement();
  displacement.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, kGrain),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t p = r.begin(); p != r.end(); ++p)
                        displacement[p] = glm::dvec3(now[p]) - glm::dvec3(then[p]);
                    });
  const std::span<const Dart> vertex_darts = cache.vertex_darts(map);
  if (rest.size() < vertex_darts.size() || positions.size() < vertex_darts.size())
    throw std::invalid_argument("cluster average: " + std::to_string(vertex_darts.size()) +
                                " vertex cells but " + std::to_string(rest.size()) +
                                " rest positions and " + std::to_string(positions.size()) +
                                " positions");
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, vertex_darts.size(), kGrain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        // per task, reused for each of its vertices: the cells and points seen around one vertex
        std::vector<std::uint32_t> cells_seen, points_seen;
        for (std::size_t vc = r.begin(); vc != r.end(); ++vc) {
          const Dart v = vertex_darts[vc];
          if (v == kNoDart) continue;
          cells_seen.clear();
          points_seen.clear();
          glm::dvec3 sum(0.0);
          foreach_dart_of_cell(map, kVertex, v, [&](Dart x) {
            const std::uint32_t f = map.cell_id(d, x);
            if (std::find(cells_seen.begin(), cells_seen.end(), f) != cells_seen.end()) return;
            cells_seen.push_back(f);
            for (const std::uint32_t k : clusters.clusters_of_cell(f))
              for (const std::uint32_t p : clusters.points(k)) {
                if (p >= n ||
                    std::find(points_seen.begin(), points_seen.end(), p) != points_seen.end())
                  continue;
                points_seen.push_back(p);
                sum += displacement[p];
              }
          });
          const glm::dvec3 base(rest[vc]);
          const auto count = static_cast<double>(points_seen.size());
          positions[vc] = glm::vec3(points_seen.empty() ? base : base + sum / count);
        }
      });
}

}  // namespace morphomap
