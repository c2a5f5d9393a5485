// Clusters: the neighbour pairs kept up to date by counting, after a frame that only broke links
// of the clusters' dimension and dropped memberships (a tear and core.UpdateZones). Each pair
// carries how many (link, cluster of one end, cluster of the other end) triples make it one, as
// the full scan counts them; a broken link takes its triples off with the memberships as they
// were, a link of a cell that left a cluster the triples it no longer makes, and a pair whose
// count reaches 0 is no longer one. No pair is walked again.
#include <algorithm>

#include "cluster_revisions.hpp"
#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

/// f(k, holds) for every cluster k that held `cell` before the drops being counted: those that
/// hold it now (holds), then those that dropped it (scratch_dropped_by_cell_, sorted by cell).
template <class F>
void Clusters::held_before(std::uint32_t cell, F&& f) const {
  for (const std::uint32_t k : clusters_of_cell(cell)) f(k, true);
  const auto& by_cell = scratch_dropped_by_cell_;
  auto it = std::lower_bound(by_cell.begin(), by_cell.end(), ClusterCell{cell, 0});
  for (; it != by_cell.end() && it->cluster == cell; ++it) f(it->cell, false);
}

/// One triple less for `pair` in the counts being updated; false when the pair has none left to
/// give, which the full counting would not have said. The pair is looked up in its first
/// cluster's row of the sorted pairs (scratch_pair_rows_), a few dozen entries.
bool Clusters::uncount(ClusterPair pair) {
  if (std::size_t{pair.a} + 1 >= scratch_pair_rows_.size()) return false;
  const auto row_end = neighbours_.begin() + scratch_pair_rows_[pair.a + 1];
  const auto at = std::lower_bound(neighbours_.begin() + scratch_pair_rows_[pair.a], row_end, pair);
  if (at == row_end || !(*at == pair)) return false;
  auto& count = scratch_counts_[static_cast<std::size_t>(at - neighbours_.begin())];
  if (count == 0) return false;
  --count;
  return true;
}

/// Every (a, b) of clusters that held x's cell and y's cell before the drops, a != b, with
/// whether each still holds its cell: the clusters of y's cell are listed once per link.
template <class F>
void Clusters::foreach_pair_across(std::uint32_t cx, std::uint32_t cy, F&& f) {
  auto& of_y = scratch_held_;
  of_y.clear();
  held_before(cy, [&](std::uint32_t b, bool holds) { of_y.emplace_back(b, holds); });
  held_before(cx, [&](std::uint32_t a, bool a_holds) {
    for (const auto& [b, b_holds] : of_y)
      if (a != b) f(a, a_holds, b, b_holds);
  });
}

bool Clusters::count_neighbours_locally(const GMap& map, std::span<const LinkChange> changes,
                                        std::span<const ClusterCell> dropped) {
  const unsigned d = cell_dimension_;
  for (const LinkChange& c : changes)
    if (c.linked || c.alpha != d || !map.is_alive(c.a) || !map.is_alive(c.b)) return false;
  auto& by_cell = scratch_dropped_by_cell_;
  by_cell.clear();
  for (const ClusterCell& m : dropped) by_cell.push_back({m.cell, m.cluster});
  std::sort(by_cell.begin(), by_cell.end());
  scratch_counts_ = link_counts_;
  // where each first cluster's pairs start in the sorted pairs
  scratch_pair_rows_.assign(size() + 1, 0);
  for (const ClusterPair& p : neighbours_) ++scratch_pair_rows_[std::size_t{p.a} + 1];
  for (std::size_t k = 1; k < scratch_pair_rows_.size(); ++k)
    scratch_pair_rows_[k] += scratch_pair_rows_[k - 1];
  bool consistent = true;
  const auto pair_of = [](std::uint32_t a, std::uint32_t b) {
    return a < b ? ClusterPair{a, b} : ClusterPair{b, a};
  };
  // the broken links, each once, with the memberships as they were
  auto& links = scratch_links_;
  links.clear();
  for (const LinkChange& c : changes) links.emplace_back(std::min(c.a, c.b), std::max(c.a, c.b));
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  for (const auto& link : links) {
    // named copies, not structured bindings: clang 14 (the sanitized tree) cannot capture those
    const Dart x = link.first, y = link.second;
    foreach_pair_across(map.cell_id(d, x), map.cell_id(d, y),
                        [&](std::uint32_t a, bool, std::uint32_t b, bool) {
                          consistent = uncount(pair_of(a, b)) && consistent;
                        });
  }
  // the links that remain at a cell that left a cluster, each once: the triples they lost
  links.clear();
  const OrbitMask mask = cell_mask(map.dimension(), d);
  if (!dropped.empty()) cell_darts_.sync(map, d);
  for (std::size_t i = 0; i < by_cell.size(); ++i) {
    if (i > 0 && by_cell[i].cluster == by_cell[i - 1].cluster) continue;  // one walk per cell
    const Dart start = cell_darts_.dart_of(map, by_cell[i].cluster);
    if (start == kNoDart) continue;
    foreach_dart_of_orbit(map, start, mask, [&](Dart x) {
      const Dart y = map.alpha(d, x);
      if (y != x) links.emplace_back(std::min(x, y), std::max(x, y));
    });
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  for (const auto& [x, y] : links) {
    foreach_pair_across(map.cell_id(d, x), map.cell_id(d, y),
                        [&](std::uint32_t a, bool a_holds, std::uint32_t b, bool b_holds) {
                          if (!a_holds || !b_holds)
                            consistent = uncount(pair_of(a, b)) && consistent;
                        });
  }
  if (!consistent) return false;
  // the pairs left with no triple are no longer neighbours
  std::size_t kept = 0;
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    if (scratch_counts_[i] == 0) continue;
    neighbours_[kept] = neighbours_[i];
    scratch_counts_[kept] = scratch_counts_[i];
    ++kept;
  }
  const bool changed = kept != neighbours_.size();
  neighbours_.resize(kept);
  scratch_counts_.resize(kept);
  link_counts_.swap(scratch_counts_);
  if (changed) revision_ = clusters_detail::next_revision();
  return true;
}

}  // namespace morphomap
