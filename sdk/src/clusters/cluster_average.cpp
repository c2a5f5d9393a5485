#include "morphomap/clusters/cluster_average.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kAverageGrain = 4096;
constexpr std::size_t kListingChunk = 16384;  // vertex ids listed by one task in a full listing

void sort_unique_from(std::vector<std::uint32_t>& out, std::size_t first) {
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  std::sort(begin, out.end());
  out.erase(std::unique(begin, out.end()), out.end());
}

/// Clusters of vertex cells (a mesh's vertices with their cache's points): a vertex follows its
/// own points, exactly. A piece of a vertex that a tear split shares its cluster with the other
/// pieces, so it follows its own side instead: its points and those of the vertices at the other
/// ends of its edges, which only its side's faces hold.
void list_vertex_of_vertex_clusters(const GMap& map, const Clusters& clusters, Dart start,
                                    std::vector<std::uint32_t>& out) {
  const std::size_t first = out.size();
  bool split = false;
  for (const std::uint32_t k : clusters.clusters_of_cell(map.cell_id(kVertex, start))) {
    for (const std::uint32_t p : clusters.points(k)) out.push_back(p);
    split = split || clusters.cells(k).size() > 1;
  }
  if (split)
    foreach_dart_of_cell(map, kVertex, start, [&](Dart x) {
      const Dart y = map.alpha(0, x);
      if (y == x) return;
      for (const std::uint32_t k : clusters.clusters_of_cell(map.cell_id(kVertex, y)))
        for (const std::uint32_t p : clusters.points(k)) out.push_back(p);
    });
  sort_unique_from(out, first);
}

/// The points vertex cell `v` (from dart `start`) follows, ascending, appended to `out`.
void list_vertex(const GMap& map, const Clusters& clusters, Dart start,
                 std::vector<std::uint32_t>& faces_seen, std::vector<std::uint32_t>& out) {
  const unsigned d = clusters.cell_dimension();
  if (d == kVertex) {
    list_vertex_of_vertex_clusters(map, clusters, start, out);
    return;
  }
  faces_seen.clear();
  const std::size_t first = out.size();
  foreach_dart_of_cell(map, kVertex, start, [&](Dart x) {
    const std::uint32_t f = map.cell_id(d, x);
    if (std::find(faces_seen.begin(), faces_seen.end(), f) != faces_seen.end()) return;
    faces_seen.push_back(f);
    for (const std::uint32_t k : clusters.clusters_of_cell(f))
      for (const std::uint32_t p : clusters.points(k)) out.push_back(p);
  });
  sort_unique_from(out, first);
}
}  // namespace

void ClusterAverageCache::list_all(const GMap& map, const Clusters& clusters) {
  const std::size_t ids = vertices_.size();
  const std::size_t chunks = (ids + kListingChunk - 1) / kListingChunk;
  // each fixed chunk of vertex ids lists alone, then the chunks are laid end to end in order
  std::vector<std::vector<std::uint32_t>> lists(chunks);
  start_.resize(ids);
  count_.resize(ids);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::vector<std::uint32_t> faces_seen;
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        auto& out = lists[c];
                        const std::size_t end = std::min(ids, (c + 1) * kListingChunk);
                        for (std::size_t v = c * kListingChunk; v < end; ++v) {
                          const Dart start = vertices_.dart_of(map, static_cast<std::uint32_t>(v));
                          if (start == kNoDart) {
                            count_[v] = kUnused;
                            continue;
                          }
                          const std::size_t before = out.size();
                          list_vertex(map, clusters, start, faces_seen, out);
                          start_[v] = static_cast<std::uint32_t>(before);  // within the chunk
                          count_[v] = static_cast<std::uint32_t>(out.size() - before);
                        }
                      }
                    });
  std::vector<std::size_t> base(chunks + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c) base[c + 1] = base[c] + lists[c].size();
  if (base[chunks] >= kUnused) throw std::length_error("cluster average: too many memberships");
  points_.resize(base[chunks]);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        std::copy(lists[c].begin(), lists[c].end(),
                                  points_.begin() + static_cast<std::ptrdiff_t>(base[c]));
                        const std::size_t end = std::min(ids, (c + 1) * kListingChunk);
                        for (std::size_t v = c * kListingChunk; v < end; ++v)
                          if (count_[v] != kUnused)
                            start_[v] += static_cast<std::uint32_t>(base[c]);
                      }
                    });
  listed_ = points_.size();
}

// An unsew along the clusters' dimension leaves every cell of that dimension and every membership
// as it was; only vertex cells that held a dart of a torn link can have other cells around them.
bool ClusterAverageCache::list_torn(const GMap& map, const Clusters& clusters) {
  const auto changes = map.changes_since(mark_);
  if (!changes) return false;
  // a tear moves the sides of vertex clusters' pieces: listed again, all of them
  if (!changes->empty() && clusters.cell_dimension() == kVertex) return false;
  for (const LinkChange& c : *changes)
    if (c.linked || c.alpha != clusters.cell_dimension()) return false;
  vertices_.sync(map, kVertex);
  if (vertices_.last_sync_was_full()) return false;
  const std::size_t ids = vertices_.size();
  start_.resize(ids, 0);
  count_.resize(ids, kUnused);
  for (const std::uint32_t v : vertices_.walked_cells()) {
    const std::size_t first = points_.size();
    list_vertex(map, clusters, vertices_.dart_of(map, v), faces_seen_, points_);
    if (count_[v] != kUnused) listed_ -= count_[v];
    start_[v] = static_cast<std::uint32_t>(first);
    count_[v] = static_cast<std::uint32_t>(points_.size() - first);
    listed_ += count_[v];
  }
  // abandoned lists outgrow the live ones: start afresh
  return points_.size() <= 2 * listed_ + 4096 && points_.size() < kUnused;
}

void ClusterAverageCache::sync(const GMap& map, const Clusters& clusters) {
  const bool same_clusters =
      clusters_ == &clusters && membership_ == clusters.membership_revision();
  full_ = !(same_clusters && list_torn(map, clusters));
  if (full_) {
    vertices_.sync(map, kVertex);
    list_all(map, clusters);
  }
  clusters_ = &clusters;
  membership_ = clusters.membership_revision();
  mark_ = map.journal_mark();
}

void cluster_average_positions(const GMap& map, const Clusters& clusters, const FrameView& now,
                               const FrameView& then, std::span<const glm::vec3> rest,
                               std::span<glm::vec3> positions, ClusterAverageCache& cache) {
  const std::uint32_t n = std::min(now.size(), then.size());
  auto& displacement = cache.displacement();
  displacement.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, kAverageGrain),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t p = r.begin(); p != r.end(); ++p)
                        displacement[p] = glm::dvec3(now[p]) - glm::dvec3(then[p]);
                    });
  cache.sync(map, clusters);
  const std::size_t vertices = cache.vertex_ids();
  if (rest.size() < vertices || positions.size() < vertices)
    throw std::invalid_argument("cluster average: " + std::to_string(vertices) +
                                " vertex cells but " + std::to_string(rest.size()) +
                                " rest positions and " + std::to_string(positions.size()) +
                                " positions");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertices, kAverageGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t vc = r.begin(); vc != r.end(); ++vc) {
                        const auto v = static_cast<std::uint32_t>(vc);
                        if (!cache.in_use(v)) continue;
                        glm::dvec3 sum(0.0);
                        std::uint32_t count = 0;
                        for (const std::uint32_t p : cache.points_of_vertex(v)) {
                          if (p >= n) break;  // ascending: the rest are past the frames too
                          sum += displacement[p];
                          ++count;
                        }
                        const glm::dvec3 base(rest[vc]);
                        positions[vc] = glm::vec3(count == 0 ? base : base + sum / double(count));
                      }
                    });
}

}  // namespace morphomap
