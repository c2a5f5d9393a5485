#include "morphomap/clusters/clusters.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "cluster_links.hpp"
#include "cluster_revisions.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"
#include "neighbour_pairs.hpp"

namespace morphomap {

// Revisions are drawn from one counter for every Clusters object, so that a cache keyed on a
// revision cannot mistake a copy assigned from other clusters for the ones it saw.
std::uint64_t clusters_detail::next_revision() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

using clusters_detail::next_revision;

namespace {

/// Whether clusters a and b are sewn along alpha_d (1) or not (0), walking the cells of the smaller
/// one until the first link, each cell walked taken from `budget`; -1 when the budget ran out.
int sewn_within(const GMap& map, const Clusters& clusters, const CellDarts& darts, std::uint32_t a,
                std::uint32_t b, std::size_t& budget) {
  const unsigned d = clusters.cell_dimension();
  const OrbitMask mask = cell_mask(map.dimension(), d);
  const bool a_smaller = clusters.cells(a).size() <= clusters.cells(b).size();
  const std::uint32_t from = a_smaller ? a : b, to = a_smaller ? b : a;
  for (const std::uint32_t c : clusters.cells(from)) {
    if (budget == 0) return -1;
    --budget;
    const Dart start = darts.dart_of(map, c);
    if (start == kNoDart) continue;
    bool found = false;
    foreach_dart_of_orbit(map, start, mask, [&](Dart x) {
      const Dart y = map.alpha(d, x);
      found = y != x && clusters.cluster_has_cell(to, map.cell_id(d, y));
      return !found;
    });
    if (found) return 1;
  }
  return 0;
}

void check_offsets(const std::vector<std::uint32_t>& offsets, std::size_t items, const char* what) {
  if (offsets.empty() || offsets.front() != 0 || offsets.back() != items)
    throw std::invalid_argument(std::string("clusters: ") + what +
                                " offsets must start at 0 and end at " + std::to_string(items));
  for (std::size_t k = 1; k < offsets.size(); ++k)
    if (offsets[k] < offsets[k - 1])
      throw std::invalid_argument(std::string("clusters: ") + what +
                                  " offsets decrease at cluster " + std::to_string(k - 1));
}

/// Inverse CSR: for every item of `values` (grouped by cluster through `offsets`), item ->
/// clusters. Clusters come out ascending for each item because clusters are visited in order.
void invert(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& values,
            std::vector<std::uint32_t>& index_offsets, std::vector<std::uint32_t>& index) {
  std::uint32_t top = 0;
  for (const std::uint32_t v : values) top = std::max(top, v + 1);
  index_offsets.assign(std::size_t{top} + 1, 0);
  for (const std::uint32_t v : values) ++index_offsets[std::size_t{v} + 1];
  for (std::size_t i = 1; i < index_offsets.size(); ++i) index_offsets[i] += index_offsets[i - 1];
  index.resize(values.size());
  // fill with a moving cursor per item: reuse the offsets shifted by one, then shift back
  for (std::size_t k = 0; k + 1 < offsets.size(); ++k)
    for (std::uint32_t j = offsets[k]; j < offsets[k + 1]; ++j)
      index[index_offsets[values[j]]++] = static_cast<std::uint32_t>(k);
  for (std::size_t i = index_offsets.size() - 1; i > 0; --i)
    index_offsets[i] = index_offsets[i - 1];
  index_offsets[0] = 0;
}
}  // namespace

void Clusters::assign(unsigned cell_dimension, std::vector<std::uint32_t> point_offsets,
                      std::vector<std::uint32_t> points, std::vector<std::uint32_t> cell_offsets,
                      std::vector<std::uint32_t> cells) {
  check_offsets(point_offsets, points.size(), "point");
  check_offsets(cell_offsets, cells.size(), "cell");
  if (point_offsets.size() != cell_offsets.size())
    throw std::invalid_argument("clusters: " + std::to_string(point_offsets.size() - 1) +
                                " clusters of points but " +
                                std::to_string(cell_offsets.size() - 1) + " of cells");
  cell_dimension_ = cell_dimension;
  point_offsets_ = std::move(point_offsets);
  points_ = std::move(points);
  cell_offsets_ = std::move(cell_offsets);
  cells_ = std::move(cells);
  cell_weights_.clear();
  neighbours_.clear();
  link_counts_.clear();
  rebuild_indices();
}

void Clusters::clear() {
  point_offsets_.clear();
  points_.clear();
  cell_offsets_.clear();
  cells_.clear();
  cell_weights_.clear();
  cell_index_offsets_.clear();
  cell_index_.clear();
  point_index_offsets_.clear();
  point_index_.clear();
  neighbours_.clear();
  link_counts_.clear();
  cell_index_weights_.clear();
  revision_ = next_revision();
  membership_revision_ = next_revision();
  restart_drop_log();
}

void Clusters::rebuild_indices() {
  invert(cell_offsets_, cells_, cell_index_offsets_, cell_index_);
  invert(point_offsets_, points_, point_index_offsets_, point_index_);
  rebuild_index_weights();
  revision_ = next_revision();
  membership_revision_ = next_revision();
  restart_drop_log();
}

bool Clusters::cluster_has_cell(std::size_t cluster, std::uint32_t cell) const {
  const auto of = clusters_of_cell(cell);
  return std::binary_search(of.begin(), of.end(), static_cast<std::uint32_t>(cluster));
}

std::size_t Clusters::inherit(std::span<const std::pair<std::uint32_t, std::uint32_t>> cell_from) {
  // (cluster, cell) memberships to add, then one merge into the CSR arrays
  scratch_pairs_.clear();
  for (const auto& [cell, from] : cell_from)
    for (const std::uint32_t k : clusters_of_cell(from))
      if (!cluster_has_cell(k, cell)) scratch_pairs_.emplace_back(k, cell);
  if (scratch_pairs_.empty()) return 0;
  std::sort(scratch_pairs_.begin(), scratch_pairs_.end());
  scratch_pairs_.erase(std::unique(scratch_pairs_.begin(), scratch_pairs_.end()),
                       scratch_pairs_.end());
  const std::size_t clusters = size();
  const bool weighted = has_cell_weights();
  // the weight each new membership takes: that of its `from` cell in the same cluster
  std::vector<float> inherited;
  if (weighted) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> by_cell(cell_from.begin(),
                                                                 cell_from.end());
    std::sort(by_cell.begin(), by_cell.end());
    inherited.reserve(scratch_pairs_.size());
    for (const auto& [k, cell] : scratch_pairs_) {
      float w = 0.0f;
      auto it = std::lower_bound(by_cell.begin(), by_cell.end(), std::pair{cell, std::uint32_t{0}});
      for (; it != by_cell.end() && it->first == cell; ++it)
        if (cluster_has_cell(k, it->second)) w = std::max(w, cell_weight(k, it->second));
      inherited.push_back(w);
    }
  }
  scratch_offsets_.assign(clusters + 1, 0);
  scratch_cells_.clear();
  scratch_cells_.reserve(cells_.size() + scratch_pairs_.size());
  scratch_weights_.clear();
  std::size_t next = 0;
  for (std::size_t k = 0; k < clusters; ++k) {
    scratch_cells_.insert(scratch_cells_.end(), cells_.begin() + cell_offsets_[k],
                          cells_.begin() + cell_offsets_[k + 1]);
    if (weighted)
      scratch_weights_.insert(scratch_weights_.end(), cell_weights_.begin() + cell_offsets_[k],
                              cell_weights_.begin() + cell_offsets_[k + 1]);
    for (; next < scratch_pairs_.size() && scratch_pairs_[next].first == k; ++next) {
      scratch_cells_.push_back(scratch_pairs_[next].second);
      if (weighted) scratch_weights_.push_back(inherited[next]);
    }
    scratch_offsets_[k + 1] = static_cast<std::uint32_t>(scratch_cells_.size());
  }
  cells_.swap(scratch_cells_);
  cell_offsets_.swap(scratch_offsets_);
  if (weighted) cell_weights_.swap(scratch_weights_);
  rebuild_indices();
  return scratch_pairs_.size();
}

void Clusters::bind(GMap& map) const {
  const unsigned d = cell_dimension_;
  map.enable_cell_ids(d);
  auto origin = map.has_attribute(d, kOriginAttribute)
                    ? map.attribute<std::uint32_t>(d, kOriginAttribute)
                    : map.add_attribute<std::uint32_t>(d, kOriginAttribute);
  auto& values = origin.column().values();
  for (std::size_t c = 0; c < values.size(); ++c) values[c] = static_cast<std::uint32_t>(c);
}

std::size_t Clusters::adopt_split_cells(GMap& map) {
  const unsigned d = cell_dimension_;
  if (!map.has_attribute(d, kOriginAttribute))
    throw std::logic_error("clusters: the map has no '" + kOriginAttribute +
                           "' attribute; call bind() first");
  auto origin = map.attribute<std::uint32_t>(d, kOriginAttribute);
  auto& values = origin.column().values();
  auto& joins = scratch_joins_;
  joins.clear();
  const auto join_if_new = [&](Dart x) {
    const std::uint32_t c = map.cell_id(d, x);
    const std::uint32_t from = values[c];
    if (from == c) return;
    values[c] = c;  // so that its other darts pass by
    if (clusters_of_cell(c).empty() && !clusters_of_cell(from).empty()) joins.emplace_back(c, from);
  };
  const auto changes = map.changes_since(adopt_mark_);
  if (changes) {
    // every cell is its own origin since the mark, except the pieces of the cells split since,
    // and each piece holds a dart of a broken link
    for (const LinkChange& c : *changes)
      for (const Dart z : {c.a, c.b})
        if (map.is_alive(z)) join_if_new(z);
  } else {
    const std::size_t n = map.capacity();
    for (Dart x = 0; x < n; ++x)
      if (map.is_alive(x)) join_if_new(x);
    for (std::size_t c = 0; c < values.size(); ++c) values[c] = static_cast<std::uint32_t>(c);
  }
  adopt_mark_ = map.journal_mark();
  const std::size_t added = inherit(joins);
  return added ? joins.size() : 0;
}

void Clusters::rebuild_neighbours(const GMap& map) {
  const unsigned d = cell_dimension_;
  neighbours_full_ = true;
  if (d > map.dimension() || !map.has_cell_ids(d)) {
    neighbours_.clear();
    link_counts_.clear();
    neighbours_mark_ = {};
    revision_ = next_revision();
    return;
  }
  const auto changes = map.changes_since(neighbours_mark_);
  const auto dropped = dropped_since(neighbours_membership_);
  const bool counted = changes && dropped && link_counts_.size() == neighbours_.size() &&
                       count_neighbours_locally(map, *changes, *dropped);
  if (!counted) link_counts_.clear();  // the recheck below does not keep them
  if (counted || (changes && dropped && update_neighbours_locally(map, *changes, *dropped))) {
    neighbours_full_ = false;
    neighbours_mark_ = map.journal_mark();
    neighbours_membership_ = membership_revision_;
    return;  // the local update bumped the revision if the pairs changed
  }
  scratch_neighbours_.swap(neighbours_);
  clusters_detail::sorted_neighbour_pairs(map, *this, neighbours_, link_counts_);
  cell_darts_.sync(map, d);  // ready for the next, local, update
  const bool changed = neighbours_ != scratch_neighbours_;
  neighbours_mark_ = map.journal_mark();
  neighbours_membership_ = membership_revision_;
  if (changed) revision_ = next_revision();
}

bool Clusters::clusters_sewn(const GMap& map, std::uint32_t a, std::uint32_t b) const {
  return !clusters_detail::foreach_link_between(map, *this, cell_darts_, a, b,
                                                [](Dart) { return false; });
}

// Only cluster pairs on both sides of a changed alpha_d link, and the pairs of a cluster that lost
// cells, can have started or stopped being neighbours; each is checked again from the cells of its
// smaller cluster, and the sorted list is merged with the answers once.
bool Clusters::update_neighbours_locally(const GMap& map, std::span<const LinkChange> changes,
                                         std::span<const ClusterCell> dropped) {
  const unsigned d = cell_dimension_;
  auto& affected = scratch_affected_;
  affected.clear();
  for (const LinkChange& c : changes)  // a link of another alpha may split or merge cells
    if (c.alpha != d || !map.is_alive(c.a) || !map.is_alive(c.b)) return false;
  // the clusters that held a cell before the drops: those holding it now and those that dropped it
  auto& by_cell = scratch_dropped_by_cell_;
  by_cell.clear();
  for (const ClusterCell& m : dropped) by_cell.push_back({m.cell, m.cluster});
  std::sort(by_cell.begin(), by_cell.end());
  const auto held_before = [&](std::uint32_t cell, auto&& f) {
    for (const std::uint32_t k : clusters_of_cell(cell)) f(k);
    auto it = std::lower_bound(by_cell.begin(), by_cell.end(), ClusterCell{cell, 0});
    for (; it != by_cell.end() && it->cluster == cell; ++it) f(it->cell);
  };
  const auto across = [&](std::uint32_t x, std::uint32_t y) {
    held_before(x, [&](std::uint32_t a) {
      held_before(y, [&](std::uint32_t b) {
        if (a != b) affected.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
      });
    });
  };
  for (const LinkChange& c : changes) across(map.cell_id(d, c.a), map.cell_id(d, c.b));
  if (!dropped.empty()) cell_darts_.sync(map, d);
  const OrbitMask mask = cell_mask(map.dimension(), d);
  for (const ClusterCell& m : dropped) {  // the links a dropped cell still has
    const Dart start = cell_darts_.dart_of(map, m.cell);
    if (start == kNoDart) continue;
    foreach_dart_of_orbit(map, start, mask, [&](Dart x) {
      const Dart y = map.alpha(d, x);
      if (y != x) across(m.cell, map.cell_id(d, y));
    });
  }
  if (affected.empty()) return true;
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  // rechecks stop at the first link they find; past as many cells as the clusters hold,
  // recomputing every pair is cheaper
  std::size_t budget = cells_.size();
  cell_darts_.sync(map, d);
  // merge: pairs not affected stay, affected ones are in when their clusters are still sewn
  auto& merged = scratch_neighbours_;
  merged.clear();
  merged.reserve(neighbours_.size() + affected.size());
  bool changed = false;
  auto kept = neighbours_.begin();
  for (const ClusterPair& p : affected) {
    for (; kept != neighbours_.end() && *kept < p; ++kept) merged.push_back(*kept);
    const bool was = kept != neighbours_.end() && *kept == p;
    if (was) ++kept;
    const int sewn = sewn_within(map, *this, cell_darts_, p.a, p.b, budget);
    if (sewn < 0) return false;
    const bool is = sewn > 0;
    if (is) merged.push_back(p);
    changed = changed || was != is;
  }
  merged.insert(merged.end(), kept, neighbours_.end());
  if (changed) {
    neighbours_.swap(merged);
    revision_ = next_revision();
  }
  return true;
}

void Clusters::set_cell_weights(std::vector<float> weights) {
  if (weights.size() != cells_.size())
    throw std::invalid_argument("clusters: " + std::to_string(weights.size()) +
                                " cell weights for " + std::to_string(cells_.size()) +
                                " cell memberships; give one weight per membership");
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!(weights[i] >= 0.0f) || weights[i] > std::numeric_limits<float>::max())
      throw std::invalid_argument("clusters: cell weight " + std::to_string(i) + " is " +
                                  std::to_string(weights[i]) + "; weights must be finite and >= 0");
  cell_weights_ = std::move(weights);
  rebuild_index_weights();
  revision_ = next_revision();
  membership_revision_ = next_revision();
  restart_drop_log();
}

float Clusters::cell_weight(std::size_t cluster, std::uint32_t cell) const {
  const auto mine = cells(cluster);
  const auto at = std::find(mine.begin(), mine.end(), cell);
  if (at == mine.end()) return 0.0f;
  if (!has_cell_weights()) return 1.0f;
  return cell_weights_[cell_offsets_[cluster] + static_cast<std::size_t>(at - mine.begin())];
}

bool Clusters::are_neighbours(std::uint32_t a, std::uint32_t b) const {
  const ClusterPair p = a < b ? ClusterPair{a, b} : ClusterPair{b, a};
  return std::binary_search(neighbours_.begin(), neighbours_.end(), p);
}

void cell_centres(GMap& map, unsigned dim, std::vector<glm::vec3>& centres) {
  map.enable_cell_ids(dim);
  auto position = map.attribute<glm::vec3>(kVertex, "position");
  const std::size_t cells = map.cell_id_capacity(dim);
  centres.assign(cells, glm::vec3(0.0f));
  std::vector<std::uint32_t> count(cells, 0);
  const std::size_t n = map.capacity();
  for (Dart x = 0; x < n; ++x) {
    if (!map.is_alive(x)) continue;
    const std::uint32_t c = map.cell_id(dim, x);
    centres[c] += position[x];
    ++count[c];
  }
  for (std::size_t c = 0; c < cells; ++c)
    if (count[c]) centres[c] /= static_cast<float>(count[c]);
}

void cell_adjacency(GMap& map, unsigned dim, std::vector<std::uint32_t>& offsets,
                    std::vector<std::uint32_t>& adjacent) {
  map.enable_cell_ids(dim);
  const std::size_t cells = map.cell_id_capacity(dim);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links;
  const std::size_t n = map.capacity();
  for (Dart x = 0; x < n; ++x) {
    if (!map.is_alive(x) || dim > map.dimension()) continue;
    const Dart y = map.alpha(dim, x);
    if (y == x) continue;
    const std::uint32_t a = map.cell_id(dim, x), b = map.cell_id(dim, y);
    if (a != b) links.emplace_back(a, b);
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  offsets.assign(cells + 1, 0);
  for (const auto& l : links) ++offsets[std::size_t{l.first} + 1];
  for (std::size_t c = 1; c <= cells; ++c) offsets[c] += offsets[c - 1];
  adjacent.resize(links.size());
  for (std::size_t k = 0; k < links.size(); ++k) adjacent[k] = links[k].second;
}

void neighbour_point_pairs(const Clusters& clusters, std::vector<PointPair>& out) {
  // fixed chunks of neighbour pairs, counted then written in parallel: the same array with any
  // number of threads (sensors rebuild it on every frame that tears)
  constexpr std::size_t kDartChunk = 16384;
  const std::span<const ClusterPair> pairs = clusters.neighbours();
  const std::size_t chunks = (pairs.size() + kDartChunk - 1) / kDartChunk;
  std::vector<std::size_t> start(chunks + 1, 0);
  const auto each_pair = [&](std::size_t c, auto&& f) {
    const std::size_t end = std::min(pairs.size(), (c + 1) * kDartChunk);
    for (std::size_t i = c * kDartChunk; i < end; ++i)
      for (const std::uint32_t a : clusters.points(pairs[i].a))
        for (const std::uint32_t b : clusters.points(pairs[i].b))
          if (a != b) f(a, b);
  };
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::size_t n = 0;
    each_pair(c, [&](std::uint32_t, std::uint32_t) { ++n; });
    start[c + 1] = n;
  });
  for (std::size_t c = 0; c < chunks; ++c) start[c + 1] += start[c];
  out.resize(start[chunks]);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    std::size_t at = start[c];
    each_pair(c, [&](std::uint32_t a, std::uint32_t b) { out[at++] = {a, b}; });
  });
}

}  // namespace morphomap
