// Clusters: memberships dropped in place (what a local zone update does after a tear), the log of
// those drops that caches derived from the memberships read to update locally, and the weights
// aligned with the cell index.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "cluster_revisions.hpp"
#include "morphomap/clusters/clusters.hpp"

namespace morphomap {

namespace {
/// Removes from `values[offsets[r], offsets[r+1])` of every row r named in `drops` (sorted by
/// row, then by value) the values listed for it, and from `aligned` (empty, or one per value)
/// the same entries, compacting in place; offsets follow. Returns the entries removed.
std::size_t compact_rows(std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& values,
                         std::vector<float>& aligned, std::span<const ClusterCell> drops) {
  const bool with = !aligned.empty();
  std::size_t write = 0, removed = 0, next = 0;
  const std::size_t rows = offsets.size() - 1;
  std::uint32_t read_start = offsets[0];
  for (std::size_t r = 0; r < rows; ++r) {
    const std::uint32_t begin = read_start, end = offsets[r + 1];
    read_start = end;
    const std::size_t first = next;
    while (next < drops.size() && drops[next].cluster == r) ++next;
    if (first == next && write == begin) {
      write = end;  // nothing dropped so far: the row stays where it is
      offsets[r + 1] = end;
      continue;
    }
    for (std::uint32_t j = begin; j < end; ++j) {
      const ClusterCell key{static_cast<std::uint32_t>(r), values[j]};
      if (first != next && std::binary_search(drops.begin() + first, drops.begin() + next, key)) {
        ++removed;
        continue;
      }
      values[write] = values[j];
      if (with) aligned[write] = aligned[j];
      ++write;
    }
    offsets[r + 1] = static_cast<std::uint32_t>(write);
  }
  values.resize(write);
  if (with) aligned.resize(write);
  return removed;
}
}  // namespace

std::size_t Clusters::drop_memberships(std::span<const ClusterCell> dropped) {
  if (dropped.empty()) return 0;
  for (std::size_t i = 0; i < dropped.size(); ++i)
    if (dropped[i].cluster >= size() || (i > 0 && !(dropped[i - 1] < dropped[i])))
      throw std::invalid_argument("clusters: memberships to drop must name clusters below " +
                                  std::to_string(size()) + ", ascending and unique");
  const std::size_t removed = compact_rows(cell_offsets_, cells_, cell_weights_, dropped);
  if (removed != dropped.size())
    throw std::invalid_argument("clusters: " + std::to_string(dropped.size() - removed) +
                                " of the memberships to drop are not held");
  auto& by_cell = scratch_dropped_by_cell_;  // rows of the cell index: (cell, cluster)
  by_cell.clear();
  for (const ClusterCell& m : dropped) by_cell.push_back({m.cell, m.cluster});
  std::sort(by_cell.begin(), by_cell.end());
  compact_rows(cell_index_offsets_, cell_index_, cell_index_weights_, by_cell);
  revision_ = clusters_detail::next_revision();
  membership_revision_ = clusters_detail::next_revision();
  if (drop_log_.size() + dropped.size() > cells_.size() + 1024) {
    restart_drop_log();  // older marks can no longer be answered
    return removed;
  }
  drop_log_.insert(drop_log_.end(), dropped.begin(), dropped.end());
  drop_marks_.emplace_back(membership_revision_, drop_log_.size());
  return removed;
}

std::optional<std::span<const ClusterCell>> Clusters::dropped_since(std::uint64_t since) const {
  for (const auto& [revision, first] : drop_marks_)
    if (revision == since)
      return std::span<const ClusterCell>(drop_log_.data() + first, drop_log_.size() - first);
  return std::nullopt;
}

void Clusters::restart_drop_log() {
  drop_log_.clear();
  drop_marks_.assign(1, {membership_revision_, 0});
}

void Clusters::rebuild_index_weights() {
  if (!has_cell_weights()) {
    cell_index_weights_.clear();
    return;
  }
  cell_index_weights_.resize(cell_index_.size());
  std::vector<std::uint32_t> cursor(cell_index_offsets_.begin(), cell_index_offsets_.end() - 1);
  for (std::size_t j = 0; j < cells_.size(); ++j)
    cell_index_weights_[cursor[cells_[j]]++] = cell_weights_[j];
}

}  // namespace morphomap
