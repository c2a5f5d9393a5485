// ZoneUpdate: the zones pruned after a modification, walking only the zones along the change.
#include <algorithm>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "morphomap/clusters/zones.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {

/// One zone's walk, reused from zone to zone and from update to update on one thread: per cell id,
/// the walk that last found it in its zone (and at which index) and the walk that reached it.
struct ZoneWalk {
  std::vector<std::uint32_t> member, slot, reached;  // per cell id
  std::uint32_t walk = 0;
  std::vector<std::uint32_t> queue;  // indices in cells(k)
  std::vector<ClusterCell> dropped;
  std::uint32_t next_walk(std::size_t cells) {
    if (member.size() < cells) {
      member.resize(cells, 0);
      slot.resize(cells, 0);
      reached.resize(cells, 0);
    }
    if (++walk == 0) {  // wrapped: forget every stamp
      std::fill(member.begin(), member.end(), 0);
      std::fill(reached.begin(), reached.end(), 0);
      walk = 1;
    }
    return walk;
  }
};

/// The member the full prune seeds from: the largest weight, ties the lowest cell id.
std::size_t seed_of(std::span<const std::uint32_t> mine, std::span<const float> w) {
  std::size_t seed = 0;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (!w.empty() && (w[i] > w[seed] || (w[i] == w[seed] && mine[i] < mine[seed]))) seed = i;
    if (w.empty() && mine[i] < mine[seed]) seed = i;
  }
  return seed;
}

/// Zone k walked from its seed through its own cells sewn along alpha_d; the members it does not
/// reach go to s.dropped.
void walk_zone(const GMap& map, const Clusters& clusters, const CellDarts& darts, std::uint32_t k,
               ZoneWalk& s) {
  const auto mine = clusters.cells(k);
  if (mine.empty()) return;
  const unsigned d = clusters.cell_dimension();
  const std::size_t capacity = map.cell_id_capacity(d);
  const std::uint32_t walk = s.next_walk(capacity);
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (mine[i] < capacity) {
      s.member[mine[i]] = walk;
      s.slot[mine[i]] = static_cast<std::uint32_t>(i);
    }
  s.queue.clear();
  const std::size_t seed = seed_of(mine, clusters.cell_weights(k));
  if (mine[seed] < capacity) {
    s.reached[mine[seed]] = walk;
    s.queue.push_back(static_cast<std::uint32_t>(seed));
  }
  const OrbitMask mask = cell_mask(map.dimension(), d);
  for (std::size_t head = 0; head < s.queue.size(); ++head) {
    const std::uint32_t c = mine[s.queue[head]];
    const Dart start = darts.dart_of(map, c);
    if (start == kNoDart) continue;
    foreach_dart_of_orbit(map, start, mask, [&](Dart x) {
      const Dart y = map.alpha(d, x);
      if (y == x) return;
      const std::uint32_t n = map.cell_id(d, y);
      if (s.member[n] != walk || s.reached[n] == walk) return;
      s.reached[n] = walk;
      s.queue.push_back(s.slot[n]);
    });
  }
  for (const std::uint32_t c : mine)
    if (c >= capacity || s.reached[c] != walk) s.dropped.push_back({k, c});
}

}  // namespace

bool ZoneUpdate::can_update_locally(const GMap& map, const Clusters& clusters,
                                    std::span<const LinkChange> changes) const {
  if (clusters_ != &clusters || membership_ != clusters.membership_revision()) return false;
  const unsigned d = clusters.cell_dimension();
  if (d > map.dimension() || !map.has_cell_ids(d)) return false;
  // a sew may merge cells (their ids freed): the full prune, as prune_dead_cells expects
  return std::none_of(changes.begin(), changes.end(), [](const LinkChange& c) { return c.linked; });
}

void ZoneUpdate::collect_zones(const GMap& map, const Clusters& clusters,
                               std::span<const LinkChange> changes) {
  const unsigned d = clusters.cell_dimension();
  zone_stamp_.resize(clusters.size(), 0);
  if (++stamp_ == 0) {
    std::fill(zone_stamp_.begin(), zone_stamp_.end(), 0);
    stamp_ = 1;
  }
  zones_.clear();
  for (const LinkChange& c : changes)
    for (const Dart z : {c.a, c.b}) {
      if (z == kNoDart || !map.is_alive(z)) continue;
      for (const std::uint32_t k : clusters.clusters_of_cell(map.cell_id(d, z)))
        if (zone_stamp_[k] != stamp_) {
          zone_stamp_[k] = stamp_;
          zones_.push_back(k);
        }
    }
  std::sort(zones_.begin(), zones_.end());
}

void ZoneUpdate::walk_zones(const GMap& map, const Clusters& clusters) {
  // the stamps persist per thread (no clearing per update); the drops are gathered per task
  static thread_local ZoneWalk walker;
  tbb::enumerable_thread_specific<std::vector<ClusterCell>> found;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, zones_.size(), 4),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      walker.dropped.clear();
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        walk_zone(map, clusters, cell_darts_, zones_[i], walker);
                      auto& mine = found.local();
                      mine.insert(mine.end(), walker.dropped.begin(), walker.dropped.end());
                    });
  dropped_.clear();
  for (const auto& list : found) dropped_.insert(dropped_.end(), list.begin(), list.end());
  std::sort(dropped_.begin(), dropped_.end());  // the same list whichever thread walked what
}

bool ZoneUpdate::up_to_date(const GMap& map, const Clusters& clusters) const {
  const auto changes = map.changes_since(mark_);
  return clusters_ == &clusters && membership_ == clusters.membership_revision() && changes &&
         changes->empty();
}

std::size_t ZoneUpdate::apply(GMap& map, Clusters& clusters) {
  const auto changes = map.changes_since(mark_);
  std::size_t dropped = 0;
  full_ = !changes || !can_update_locally(map, clusters, *changes);
  if (!clusters.empty()) clusters.adopt_split_cells(map);
  if (!clusters.empty()) {
    // every zone when the journal cannot tell; the drops in place either way, so that the
    // neighbour pairs are rechecked only around the cells dropped
    if (full_) {
      zones_.resize(clusters.size());
      for (std::size_t k = 0; k < zones_.size(); ++k) zones_[k] = static_cast<std::uint32_t>(k);
    } else {
      collect_zones(map, clusters, *changes);
    }
    map.enable_cell_ids(clusters.cell_dimension());
    cell_darts_.sync(map, clusters.cell_dimension());
    walk_zones(map, clusters);
    dropped = clusters.drop_memberships(dropped_);
  }
  clusters.rebuild_neighbours(map);
  clusters_ = &clusters;
  membership_ = clusters.membership_revision();
  mark_ = map.journal_mark();
  return dropped;
}

}  // namespace morphomap
