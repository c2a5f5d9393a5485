// VertexZones' table: built from every vertex, or brought up to date from the map's change journal
// and the memberships the clusters dropped.
#include <algorithm>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "morphomap/clusters/vertex_zones.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {

constexpr std::uint32_t kNoEntry = ~std::uint32_t{0};

/// The clusters and weights of the vertex of dart v (see the file comment of the header),
/// appended to `clusters` and `weights`: the same values whichever dart of the vertex v is, since
/// the memberships are sorted before they are summed.
void vertex_entry(const GMap& map, const Clusters& clusters, Dart v,
                  std::vector<std::uint32_t>& incident,
                  std::vector<std::pair<std::uint32_t, float>>& acc,
                  std::vector<std::uint32_t>& out_clusters, std::vector<float>& out_weights) {
  const unsigned d = clusters.cell_dimension();
  const std::size_t cells = clusters.cell_index_size();
  incident.clear();
  foreach_dart_of_cell(map, kVertex, v, [&](Dart x) {
    const std::uint32_t c = map.cell_id(d, x);
    if (std::find(incident.begin(), incident.end(), c) == incident.end()) incident.push_back(c);
  });
  acc.clear();
  for (const std::uint32_t c : incident) {
    if (c >= cells) continue;
    const auto of = clusters.clusters_of_cell(c);
    const auto w = clusters.weights_of_cell(c);
    for (std::size_t j = 0; j < of.size(); ++j) acc.emplace_back(of[j], w.empty() ? 1.0f : w[j]);
  }
  std::sort(acc.begin(), acc.end());
  const float share = incident.empty() ? 0.0f : 1.0f / static_cast<float>(incident.size());
  for (std::size_t i = 0; i < acc.size();) {
    const std::uint32_t k = acc[i].first;
    double sum = 0.0;
    for (; i < acc.size() && acc[i].first == k; ++i) sum += acc[i].second;
    const auto w = static_cast<float>(sum * share);
    if (w > 0.0f) {
      out_clusters.push_back(k);
      out_weights.push_back(w);
    }
  }
}

}  // namespace

bool VertexZones::update(const GMap& map, const Clusters& clusters) {
  const auto changes = map.changes_since(mark_);
  const bool same = clusters_ == &clusters && membership_ == clusters.membership_revision();
  if (same && changes && changes->empty()) return false;
  const auto dropped = clusters_ == &clusters ? clusters.dropped_since(membership_) : std::nullopt;
  full_ = !changes || !dropped || !update_locally(map, clusters, *changes, *dropped);
  if (full_) rebuild(map, clusters);
  clusters_ = &clusters;
  membership_ = clusters.membership_revision();
  mark_ = map.journal_mark();
  return true;
}

void VertexZones::rebuild(const GMap& map, const Clusters& clusters) {
  vertex_.clear();
  start_.clear();
  count_.clear();
  dart_.clear();
  cluster_.clear();
  weight_.clear();
  unused_ = 0;
  entry_of_.assign(map.has_cell_ids(kVertex) ? map.cell_id_capacity(kVertex) : 0, kNoEntry);
  if (!clusters.empty())
    foreach_cell(map, kVertex, [&](Dart v) {
      const std::uint32_t id = map.cell_id(kVertex, v);
      entry_of_[id] = static_cast<std::uint32_t>(vertex_.size());
      vertex_.push_back(id);
      dart_.push_back(v);
      start_.push_back(static_cast<std::uint32_t>(cluster_.size()));
      vertex_entry(map, clusters, v, scratch_.incident, scratch_.acc, cluster_, weight_);
      count_.push_back(static_cast<std::uint32_t>(cluster_.size()) - start_.back());
    });
  room_ = count_;
  stamp_.assign(vertex_.size(), 0);
}

/// Marks the entry of x's vertex to be computed again from x, adding an entry for a vertex split
/// off since the last update.
void VertexZones::touch(const GMap& map, Dart x) {
  const std::uint32_t id = map.cell_id(kVertex, x);
  if (id >= entry_of_.size()) entry_of_.resize(map.cell_id_capacity(kVertex), kNoEntry);
  std::uint32_t e = entry_of_[id];
  if (e == kNoEntry) {
    e = entry_of_[id] = static_cast<std::uint32_t>(vertex_.size());
    vertex_.push_back(id);
    dart_.push_back(x);
    start_.push_back(static_cast<std::uint32_t>(cluster_.size()));
    count_.push_back(0);
    room_.push_back(0);
    stamp_.push_back(0);
  }
  dart_[e] = x;  // the entry's old dart may have gone to the piece split off
  if (stamp_[e] == run_) return;
  stamp_[e] = run_;
  touched_.push_back(e);
}

/// Every touched entry computed again, in parallel over fixed chunks of entries (each chunk's
/// results in a list of its own), then written in the entries' order: the same table whatever
/// the threads.
void VertexZones::recompute_touched(const GMap& map, const Clusters& clusters) {
  constexpr std::size_t kChunk = 512;
  struct Part {
    std::vector<std::uint32_t> clusters, counts;
    std::vector<float> weights;
  };
  const std::size_t chunks = (touched_.size() + kChunk - 1) / kChunk;
  std::vector<Part> parts(chunks);
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    Scratch& s = scratch.local();
    Part& p = parts[c];
    for (std::size_t i = c * kChunk; i < std::min(touched_.size(), (c + 1) * kChunk); ++i) {
      const std::size_t before = p.clusters.size();
      vertex_entry(map, clusters, dart_[touched_[i]], s.incident, s.acc, p.clusters, p.weights);
      p.counts.push_back(static_cast<std::uint32_t>(p.clusters.size() - before));
    }
  });
  for (std::size_t c = 0; c < chunks; ++c) {
    std::size_t at = 0;
    for (std::size_t j = 0; j < parts[c].counts.size(); ++j) {
      place(touched_[c * kChunk + j], parts[c].clusters.data() + at, parts[c].weights.data() + at,
            parts[c].counts[j]);
      at += parts[c].counts[j];
    }
  }
}

/// Entry e becomes these clusters and weights: in its place when they fit, else at the end.
void VertexZones::place(std::size_t e, const std::uint32_t* k, const float* w,
                        std::uint32_t count) {
  if (count > room_[e]) {
    unused_ += room_[e];
    start_[e] = static_cast<std::uint32_t>(cluster_.size());
    room_[e] = count;
    cluster_.resize(cluster_.size() + count);
    weight_.resize(weight_.size() + count);
  }
  std::copy(k, k + count, cluster_.begin() + start_[e]);
  std::copy(w, w + count, weight_.begin() + start_[e]);
  count_[e] = count;
}

bool VertexZones::update_locally(const GMap& map, const Clusters& clusters,
                                 std::span<const LinkChange> changes,
                                 std::span<const ClusterCell> dropped) {
  const unsigned d = clusters.cell_dimension();
  if (clusters.empty() || vertex_.empty() || !map.has_cell_ids(d) || !map.has_cell_ids(kVertex))
    return false;
  for (const LinkChange& c : changes)  // a sew may merge vertices, another alpha split cells
    if (c.linked || c.alpha != d) return false;
  if (++run_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    run_ = 1;
  }
  touched_.clear();
  for (const LinkChange& c :
       changes)  // every piece of a split vertex holds an end of a broken link
    for (const Dart z : {c.a, c.b})
      if (z != kNoDart && map.is_alive(z)) touch(map, z);
  if (!dropped.empty()) cell_darts_.sync(map, d);
  for (const ClusterCell& m : dropped) {
    const Dart start = cell_darts_.dart_of(map, m.cell);
    if (start != kNoDart) foreach_dart_of_cell(map, d, start, [&](Dart x) { touch(map, x); });
  }
  recompute_touched(map, clusters);
  return unused_ <= cluster_.size() / 2;  // too much left behind: rebuild compactly
}

}  // namespace morphomap
