#include <algorithm>
#include <limits>
#include <numeric>

#include "morphomap/topology/census.hpp"

namespace morphomap {

namespace {
constexpr std::uint32_t kLastStamp = std::numeric_limits<std::uint32_t>::max() - 2;
}  // namespace

bool ComponentNames::update(const GMap& m, std::span<const LinkChange> changes,
                            std::size_t& count) {
  if (!known_ || labels_.size() != m.capacity()) return false;
  for (const LinkChange& c : changes)
    if (c.linked) return false;  // a sew may join components: count again
  if (changes.empty()) return true;

  // The ends of the broken links, grouped where they provably still touch: two darts of one
  // numbered cell are connected (a cell is an orbit).
  ends_.clear();
  for (const LinkChange& c : changes) {
    ends_.push_back(c.a);
    ends_.push_back(c.b);
  }
  const auto ends = static_cast<std::uint32_t>(ends_.size());
  end_parent_.resize(ends);
  std::iota(end_parent_.begin(), end_parent_.end(), 0u);
  const auto find = [&](std::uint32_t x) {
    while (end_parent_[x] != x) x = end_parent_[x] = end_parent_[end_parent_[x]];
    return x;
  };
  const auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) end_parent_[std::max(a, b)] = std::min(a, b);  // a class is named by its first end
  };
  if (++batch_ == 0) {
    for (auto& b : cell_batch_) std::fill(b.begin(), b.end(), 0);
    batch_ = 1;
  }
  const unsigned n = m.dimension();
  cell_batch_.resize(n + 1);
  cell_end_.resize(n + 1);
  for (unsigned dim = 0; dim <= n; ++dim) {
    if (!m.has_cell_ids(dim)) continue;
    auto& batch = cell_batch_[dim];
    auto& first_end = cell_end_[dim];
    batch.resize(m.cell_id_capacity(dim), 0);
    first_end.resize(m.cell_id_capacity(dim), 0);
    for (std::uint32_t i = 0; i < ends; ++i) {
      const std::uint32_t c = m.cell_id(dim, ends_[i]);
      if (batch[c] == batch_) {
        unite(i, first_end[c]);
      } else {
        batch[c] = batch_;
        first_end[c] = i;
      }
    }
  }

  // Every piece a component broke into holds an end. Per old name, the first group seen is its
  // witness; every other group of that name is explored against it: met, they stay one; one side
  // alone, it is a component of its own and gets a new name (a witness renamed hands over).
  const std::uint32_t first_new_label = next_label_;
  witness_.clear();
  for (std::uint32_t i = 0; i < ends; ++i) {
    if (find(i) != i) continue;
    const Dart z = ends_[i];
    const std::uint32_t label = labels_[z];
    if (label >= first_new_label) continue;  // in a piece named in this batch: exact already
    auto it = witness_.find(label);
    if (it == witness_.end()) {
      witness_.emplace(label, z);
      continue;
    }
    const Dart w = it->second;
    if (labels_[w] != label) {
      it->second = z;
      continue;
    }
    switch (explore_in_turns(m, w, z)) {
      case Meeting::met:
        break;
      case Meeting::first_alone:
        name_afresh(side_[0]);
        ++count;
        it->second = z;
        break;
      case Meeting::second_alone:
        name_afresh(side_[1]);
        ++count;
        break;
    }
  }
  if (next_label_ >= kLastStamp) known_ = false;  // out of names: the next count names again
  return true;
}

ComponentNames::Meeting ComponentNames::explore_in_turns(const GMap& m, Dart first, Dart second) {
  if (first == second) return Meeting::met;
  if (stamp_ >= kLastStamp || seen_.size() != m.capacity()) {
    seen_.assign(m.capacity(), 0);
    stamp_ = 0;
  }
  const std::uint32_t mine[2] = {stamp_ + 1, stamp_ + 2};
  stamp_ += 2;
  const unsigned n = m.dimension();
  std::size_t head[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    side_[s].clear();
    const Dart start = s == 0 ? first : second;
    side_[s].push_back(start);
    seen_[start] = mine[s];
  }
  for (;;) {
    for (int s = 0; s < 2; ++s) {
      if (head[s] == side_[s].size()) return s == 0 ? Meeting::first_alone : Meeting::second_alone;
      const Dart x = side_[s][head[s]++];
      for (unsigned i = 0; i <= n; ++i) {
        const Dart y = m.alpha(i, x);
        if (y == x || seen_[y] == mine[s]) continue;
        if (seen_[y] == mine[1 - s]) return Meeting::met;
        seen_[y] = mine[s];
        side_[s].push_back(y);
      }
    }
  }
}

void ComponentNames::name_afresh(std::span<const Dart> component) {
  const std::uint32_t label = next_label_++;
  for (const Dart d : component) labels_[d] = label;
}

}  // namespace morphomap
