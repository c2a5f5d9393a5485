#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

#include "morphomap/topology/census.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::uint32_t kLastStamp = std::numeric_limits<std::uint32_t>::max() - 2;
constexpr unsigned kMaxTwins = kMaxDimension;  // alpha_i, |i - k| >= 2, i <= n
constexpr std::uint32_t kNoLabel = std::numeric_limits<std::uint32_t>::max();
// A breadth-first step costs a few cache misses per node wherever the map does not fit in the
// cache (180 ns a face at 512^2 quads, 500-650 ns at 2048^2), where counting every node anew
// streams through the darts on every core (11-13 ns a face): census_bench. So an exploration gives
// up after reaching a 64th of the nodes and the components are counted anew, which bounds a frame
// that tears a map in halves at about 1.5 times a count from scratch, and pieces smaller than a
// 128th of the map (both sides of a tear are explored alike) still cost only their size. Maps of
// a few thousand nodes always explore.
constexpr std::size_t kNodesPerExploredNode = 64;
constexpr std::size_t kMinExplorationBudget = 1024;
// A long tear that separates nothing has tens of thousands of ends whose two sides meet within a
// few steps (around the ends of the new cut): the budget grows with the ends, so such a frame is
// carried at about the cost of its ends, as before the budget (the fabric model at 1000^2).
constexpr std::size_t kReachPerGroup = 8;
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

  ends_.clear();
  for (const LinkChange& c : changes) {
    ends_.push_back(c.a);
    ends_.push_back(c.b);
  }
  group_by_node(m);
  budget_ = std::max(kMinExplorationBudget, nodes / kNodesPerExploredNode) +
            kReachPerGroup * groups_.size();
  // Every piece a component broke into holds an end, so the groups of one old name are explored
  // together until one set of them is left. Groups come in the journal's order, the same each
  // run; a stable sort keeps it within a name.
  const auto by_name = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (!std::is_sorted(groups_.begin(), groups_.end(), by_name))
    std::stable_sort(groups_.begin(), groups_.end(), by_name);
  for (std::size_t first = 0; first < groups_.size();) {
    std::size_t last = first + 1;
    while (last < groups_.size() && groups_[last].first == groups_[first].first) ++last;
    if (last - first > 1) {
      const auto named = separate(m, std::span(groups_).subspan(first, last - first));
      if (!named) return false;  // over budget: the caller counts anew
      count += *named;
    }
    first = last;
  }
  if (next_label_ >= kLastStamp) known_ = false;  // out of names: the next count names again
  return true;
}

// Ends in one node are one group: a node is a cell (or a dart), so connected. Grouping by the
// numbered cells of other dimensions too would merge more of them, at a lookup per end and
// dimension; the few more sources this leaves meet their neighbours at their first step instead.
// (Darts are the nodes only when no dimension is numbered, so there is nothing else to group by.)
void ComponentNames::group_by_node(const GMap& m) {
  const std::uint32_t* node_ids = node_id_array(m);
  const std::uint32_t mark = take_stamps(1) + 1;
  // the ends' nodes first, loads that do not wait for each other, then the tests on them
  end_nodes_.resize(ends_.size());
  for (std::size_t i = 0; i < ends_.size(); ++i)
    end_nodes_[i] = node_ids ? node_ids[ends_[i]] : ends_[i];
  groups_.clear();
  for (std::size_t i = 0; i < ends_.size(); ++i) {
    const std::uint32_t node = end_nodes_[i];
    if (seen_[node] == mark) continue;
    seen_[node] = mark;
    groups_.emplace_back(labels_[node], ends_[i]);
  }
}

// The node of each dart as an array, or null when the darts are the nodes.
const std::uint32_t* ComponentNames::node_id_array(const GMap& m) const {
  return node_dim_ < 0 ? nullptr : m.cell_id_array(static_cast<unsigned>(node_dim_)).data();
}

// Stamps base + 1 .. base + k in seen_, unused so far: a node holding another is unseen.
std::uint32_t ComponentNames::take_stamps(std::uint32_t k) {
  if (seen_.size() != labels_.size() || stamp_ >= kLastStamp - k) {
    seen_.assign(labels_.size(), 0);
    stamp_ = 0;
  }
  const std::uint32_t base = stamp_;
  stamp_ += k;
  return base;
}

// The groups (all of one old name) are the sources of one breadth-first exploration, their
// queues taken together, one level after another: a node reached from two sets of sources joins
// them; a set with nothing left to explore is a component of its own and gets a new name. When one
// set is left it is the rest of the old component, keeping its name, and nobody explores it
// further: the cost is about the pieces torn off. One queue for every source keeps the work in
// the order the journal gave, which is the map's memory order when the tear went through it so.
std::optional<std::size_t> ComponentNames::separate(
    const GMap& m, std::span<const std::pair<std::uint32_t, Dart>> groups) {
  const auto k = static_cast<std::uint32_t>(groups.size());
  const std::uint32_t base = take_stamps(k);  // set root r marks its nodes base + 1 + r
  set_parent_.resize(k);
  std::iota(set_parent_.begin(), set_parent_.end(), 0u);
  pending_.assign(k, 0);  // per set root: its nodes queued and not explored yet
  set_label_.assign(k, kNoLabel);
  const auto root = [&](std::uint32_t x) {
    while (set_parent_[x] != x) x = set_parent_[x] = set_parent_[set_parent_[x]];
    return x;
  };
  std::uint32_t sets = k;
  // raw arrays: the loop below writes uint32s, which would make the compiler reload the map's
  const std::uint32_t* node_ids = node_id_array(m);
  const auto node_at = [node_ids](Dart d) { return node_ids ? node_ids[d] : d; };
  // From a node of the set whose root is r (kept current as sets join): marks the node of d with
  // r and queues it, or joins the set that marked it, whose root then names both.
  const auto reach = [&](std::uint32_t& r, Dart d) {
    const std::uint32_t node = node_at(d);
    std::uint32_t& seen = seen_[node];
    if (seen == base + 1 + r) return;
    if (seen > base && seen <= base + k) {
      std::uint32_t other = root(seen - base - 1);
      if (other == r) return;
      if (other < r) std::swap(other, r);
      set_parent_[other] = r;
      pending_[r] += pending_[other];
      --sets;
      return;
    }
    seen = base + 1 + r;
    queue_.push_back({d, node, r});
    ++pending_[r];
  };
  queue_.clear();
  for (std::uint32_t j = 0; j < k; ++j) {
    std::uint32_t r = root(j);
    reach(r, groups[j].second);
  }

  const unsigned n = m.dimension();
  const auto kk = static_cast<unsigned>(node_dim_);
  const OrbitMask node_mask = node_dim_ < 0 ? OrbitMask{0} : cell_mask(n, kk);
  const Dart* across = node_dim_ < 0 ? nullptr : m.alpha_array(kk).data();
  // alpha_i with |i - k| >= 2 commutes with alpha_k: z and alpha_i z lead to one node, so only the
  // smaller of the two is followed
  const Dart* twins[kMaxTwins] = {};
  unsigned twin_count = 0;
  for (unsigned i = 0; i <= n && across; ++i)
    if (i + 2 <= kk || i >= kk + 2) twins[twin_count++] = m.alpha_array(i).data();
  const auto first_of_twins = [&](Dart z) {
    for (unsigned t = 0; t < twin_count; ++t)
      if (twins[t][z] < z) return false;
    return true;
  };
  std::size_t named = 0;
  for (std::size_t head = 0; head < queue_.size() && sets > 1; ++head) {
    if (queue_.size() > budget_) return std::nullopt;
    const auto [x, node, source] = queue_[head];
    std::uint32_t r = root(source);
    // the links that leave x's node: every alpha from a dart, alpha_k from a k-cell's darts
    if (node_dim_ < 0) {
      for (unsigned i = 0; i <= n; ++i)
        if (const Dart y = m.alpha(i, x); y != x) reach(r, y);
    } else {
      foreach_dart_of_orbit(m, x, node_mask, [&](Dart z) {
        if (const Dart y = across[z]; y != z && first_of_twins(z)) reach(r, y);
      });
    }
    if (--pending_[r] > 0) continue;
    // nothing left to explore: a component of its own, which no other set can reach (a set joins
    // every set whose nodes it meets)
    set_label_[r] = next_label_++;
    ++named;
    --sets;
  }
  budget_ -= std::min(budget_, queue_.size());
  if (named > 0)
    for (const auto& [d, node, source] : queue_)
      if (const std::uint32_t label = set_label_[root(source)]; label != kNoLabel)
        labels_[node] = label;
  return named;
}

}  // namespace morphomap
