#include <algorithm>
#include <limits>
#include <numeric>

#include "morphomap/topology/census.hpp"
#include "morphomap/topology/traversal.hpp"

#include <tbb/parallel_for.h>

namespace morphomap {

namespace {
constexpr std::uint32_t kLastStamp = std::numeric_limits<std::uint32_t>::max() - 2;
constexpr std::uint32_t kNoMember = std::numeric_limits<std::uint32_t>::max();
}  // namespace

bool ComponentNames::update(const GMap& m, std::span<const LinkChange> changes,
                            std::size_t& count) {
  if (!known_) return false;
  if (node_dim_ >= 0 && !m.has_cell_ids(static_cast<unsigned>(node_dim_))) return false;
  const std::size_t nodes =
      node_dim_ < 0 ? m.capacity() : m.cell_id_capacity(static_cast<unsigned>(node_dim_));
  if (labels_.size() != nodes) return false;
  // a sew may join components; an unsew of another alpha than the nodes' may split a node
  for (const LinkChange& c : changes)
    if (c.linked || (node_dim_ >= 0 && c.alpha != node_dim_)) return false;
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
    if (a != b) end_parent_[std::max(a, b)] = std::min(a, b);  // a group is named by its first end
  };
  if (++batch_ == 0) {
    for (auto& cells : cell_first_end_) std::fill(cells.begin(), cells.end(), 0);
    batch_ = 1;
  }
  const unsigned n = m.dimension();
  cell_first_end_.resize(n + 1);
  end_joins_.resize(n + 1);
  const std::uint64_t batch = std::uint64_t{batch_} << 32;
  // One pass per numbered dimension, in parallel, each listing the ends it joins. After an unsew
  // of alpha_n, an end's (n-1)-cell lies inside its n-cell: with n-cells as nodes that dimension
  // proves nothing more.
  tbb::parallel_for(0u, n + 1, [&](unsigned dim) {
    auto& joins = end_joins_[dim];
    joins.clear();
    if (!m.has_cell_ids(dim) || (node_dim_ == static_cast<int>(n) && dim + 1 == n)) return;
    auto& first_end = cell_first_end_[dim];
    first_end.resize(m.cell_id_capacity(dim), 0);
    for (std::uint32_t i = 0; i < ends; ++i) {
      std::uint64_t& seen = first_end[m.cell_id(dim, ends_[i])];
      if ((seen & ~std::uint64_t{0xffffffff}) == batch)
        joins.emplace_back(i, static_cast<std::uint32_t>(seen));
      else
        seen = batch | i;
    }
  });
  for (const auto& joins : end_joins_)
    for (const auto& [a, b] : joins) unite(a, b);

  // Every piece a component broke into holds an end, so the groups of one old name are explored
  // together, each from its ends, in turns, until one set of them is left.
  groups_.clear();
  for (std::uint32_t i = 0; i < ends; ++i)
    if (find(i) == i) groups_.emplace_back(labels_[node_of(m, ends_[i])], ends_[i]);
  std::sort(groups_.begin(), groups_.end());  // by old name, then by dart: the same order each run
  for (std::size_t first = 0; first < groups_.size();) {
    std::size_t last = first + 1;
    while (last < groups_.size() && groups_[last].first == groups_[first].first) ++last;
    if (last - first > 1) count += separate(m, std::span(groups_).subspan(first, last - first));
    first = last;
  }
  if (next_label_ >= kLastStamp) known_ = false;  // out of names: the next count names again
  return true;
}

// The groups (all of one old name) are sources of one breadth-first exploration in turns: a node
// reached from two sets of sources joins them; a set whose queues all run out is a component of
// its own and gets a new name. When one set is left it is the rest of the old component, keeping
// its name, and nobody explores it further: the cost is about the pieces torn off.
std::size_t ComponentNames::separate(const GMap& m,
                                     std::span<const std::pair<std::uint32_t, Dart>> groups) {
  const auto k = static_cast<std::uint32_t>(groups.size());
  if (seen_.size() != labels_.size() || stamp_ >= kLastStamp - k) {
    seen_.assign(labels_.size(), 0);
    stamp_ = 0;
  }
  const std::uint32_t base = stamp_;  // source j marks its nodes base + 1 + j
  stamp_ += k;
  queues_.resize(std::max<std::size_t>(queues_.size(), k));
  head_.assign(k, 0);
  set_parent_.resize(k);
  std::iota(set_parent_.begin(), set_parent_.end(), 0u);
  open_queues_.assign(k, 1);  // per set root: member queues not run out
  next_member_.assign(k, kNoMember);
  last_member_.resize(k);
  std::iota(last_member_.begin(), last_member_.end(), 0u);
  const auto root = [&](std::uint32_t x) {
    while (set_parent_[x] != x) x = set_parent_[x] = set_parent_[set_parent_[x]];
    return x;
  };
  std::uint32_t sets = k;
  const auto join = [&](std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    set_parent_[b] = a;
    open_queues_[a] += open_queues_[b];
    next_member_[last_member_[a]] = b;
    last_member_[a] = last_member_[b];
    --sets;
  };
  for (std::uint32_t j = 0; j < k; ++j) {
    queues_[j].clear();
    const Dart start = groups[j].second;
    std::uint32_t& seen = seen_[node_of(m, start)];
    if (seen > base && seen <= base + k) {
      join(j, seen - base - 1);  // two groups from one node
      open_queues_[root(j)] -= 1;
      continue;
    }
    seen = base + 1 + j;
    queues_[j].push_back(start);
  }
  const unsigned n = m.dimension();
  const auto kk = static_cast<unsigned>(node_dim_);
  const OrbitMask node_mask = node_dim_ < 0 ? OrbitMask{0} : cell_mask(n, kk);
  std::size_t named = 0;
  while (sets > 1) {
    for (std::uint32_t j = 0; j < k && sets > 1; ++j) {
      if (head_[j] == queues_[j].size()) continue;
      const Dart x = queues_[j][head_[j]++];
      // the links that leave x's node: every alpha from a dart, alpha_k from a k-cell's darts
      const auto leave = [&](Dart z, unsigned i) {
        const Dart y = m.alpha(i, z);
        if (y == z) return;
        std::uint32_t& seen = seen_[node_of(m, y)];
        if (seen > base && seen <= base + k) {
          join(j, seen - base - 1);
          return;
        }
        seen = base + 1 + j;
        queues_[j].push_back(y);
      };
      if (node_dim_ < 0) {
        for (unsigned i = 0; i <= n; ++i) leave(x, i);
      } else {
        foreach_dart_of_orbit(m, x, node_mask, [&](Dart z) { leave(z, kk); });
      }
      if (head_[j] < queues_[j].size()) continue;
      const std::uint32_t r = root(j);
      if (--open_queues_[r] > 0) continue;
      // every queue of the set ran out: a component of its own
      const std::uint32_t label = next_label_++;
      for (std::uint32_t member = r; member != kNoMember; member = next_member_[member])
        for (const Dart d : queues_[member]) labels_[node_of(m, d)] = label;
      ++named;
      --sets;
      // nothing else can reach it: a set joins every set its exploration touches
    }
  }
  return named;
}

}  // namespace morphomap
