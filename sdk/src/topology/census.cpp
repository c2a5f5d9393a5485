#include "morphomap/topology/census.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <functional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace morphomap {

namespace {

constexpr std::size_t kCensusGrain = 1 << 16;

// Sums f(d) over the darts; integer sums, so the total is the same whatever the split.
template <class F>
std::size_t sum_over_darts(std::size_t n, F&& f) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, kCensusGrain), std::size_t{0},
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t sum) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) sum += f(static_cast<Dart>(i));
        return sum;
      },
      std::plus<>());
}

// A concurrent union-find whose links always go from the larger root to the smaller, so a
// parent is never larger than its child and path halving (a relaxed store of an ancestor) cannot
// undo another thread's link. Each successful link joins two classes: the number of classes is
// the nodes minus the successes, whichever thread wins which race.
class ConcurrentForest {
 public:
  explicit ConcurrentForest(std::vector<std::uint32_t>& parent) : parent_(parent) {}

  void reset(std::size_t nodes) {
    parent_.resize(nodes);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes, kCensusGrain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          parent_[i] = static_cast<std::uint32_t>(i);
                      });
  }

  /// The root of x's class (once no unite runs any more: a stable class name).
  std::uint32_t root(std::uint32_t x) { return find(x); }

  /// True when a and b were in different classes (and now are in one).
  bool unite(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return false;
      if (a < b) std::swap(a, b);
      std::uint32_t expected = a;  // a is still a root, or someone linked it meanwhile
      if (std::atomic_ref<std::uint32_t>(parent_[a])
              .compare_exchange_strong(expected, b, std::memory_order_acq_rel,
                                       std::memory_order_acquire))
        return true;
    }
  }

 private:
  std::uint32_t load(std::uint32_t x) const {
    return std::atomic_ref<std::uint32_t>(parent_[x]).load(std::memory_order_acquire);
  }
  std::uint32_t find(std::uint32_t x) {
    for (std::uint32_t p = load(x); p != x; p = load(x)) {
      const std::uint32_t grandparent = load(p);
      if (grandparent != p)
        std::atomic_ref<std::uint32_t>(parent_[x]).store(grandparent, std::memory_order_relaxed);
      x = grandparent;
    }
    return x;
  }

  std::vector<std::uint32_t>& parent_;
};

// Whether d is the smallest dart of its orbit under alpha_i and alpha_j (any two involutions):
// the orbit is a cycle or a path alternating the two, walked from d until a smaller dart, d
// again, or an end (then the other way). Only a dart smaller than both neighbours walks at all.
bool smallest_of_alternating_orbit(const GMap& m, Dart d, unsigned i, unsigned j) {
  if (m.alpha(i, d) < d || m.alpha(j, d) < d) return false;
  for (const unsigned first : {i, j}) {
    Dart x = d;
    unsigned next = first;
    for (;;) {
      const Dart y = m.alpha(next, x);
      if (y == x) break;  // an end of a path: walk the other way from d
      if (y == d) return true;
      if (y < d) return false;
      x = y;
      next = next == i ? j : i;
    }
  }
  return true;
}

std::vector<unsigned> involutions_of(OrbitMask mask) {
  std::vector<unsigned> out;
  for (unsigned i = 0; mask >> i; ++i)
    if (mask & alpha_bit(i)) out.push_back(i);
  return out;
}

// The numbered dimension with the fewest ids whose cells lie inside the orbits of `mask` (its
// cell mask a subset of `mask`), or -1.
int coarsest_numbered_dimension(const GMap& m, OrbitMask mask) {
  int best = -1;
  for (unsigned k = 0; k <= m.dimension(); ++k) {
    if (!m.has_cell_ids(k) || (cell_mask(m.dimension(), k) & ~mask)) continue;
    if (best < 0 || m.cell_id_capacity(k) < m.cell_id_capacity(static_cast<unsigned>(best)))
      best = static_cast<int>(k);
  }
  return best;
}

// With `labels`, also names each node's orbit, a node being a cell of the numbered dimension the
// count runs over (`prefer` when it is numbered and inside the orbits, else the coarsest) or a
// dart: labels[node] is the root of its class, below *label_end, and *node_dim that dimension or
// -1.
std::size_t count_by_union_find(const GMap& m, OrbitMask mask, std::vector<std::uint32_t>& parent,
                                std::vector<std::uint32_t>* labels = nullptr,
                                std::uint32_t* label_end = nullptr, int* node_dim = nullptr,
                                int prefer = -1) {
  ConcurrentForest forest(parent);
  const std::size_t n = m.capacity();
  int coarse = coarsest_numbered_dimension(m, mask);
  if (prefer >= 0 && m.has_cell_ids(static_cast<unsigned>(prefer)) &&
      !(cell_mask(m.dimension(), static_cast<unsigned>(prefer)) & ~mask))
    coarse = prefer;
  const auto name_nodes = [&] {
    if (!labels) return;
    labels->resize(parent.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, parent.size(), kCensusGrain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          (*labels)[i] = forest.root(static_cast<std::uint32_t>(i));
                      });
    *label_end = static_cast<std::uint32_t>(parent.size());
    *node_dim = coarse;
  };
  if (coarse >= 0) {
    // the k-cells are already classes: only the alpha_k links (if any) can join two of them
    const auto k = static_cast<unsigned>(coarse);
    forest.reset(m.cell_id_capacity(k));
    if (!(mask & alpha_bit(k))) {
      name_nodes();
      return m.cell_id_count(k);
    }
    // alpha_i (|i - k| >= 2, i in the k-cell) commutes with alpha_k: the link of alpha_i d joins
    // the same two k-cells as the link of d, so only the smaller of the two is tried
    std::vector<unsigned> twins;
    for (const unsigned i : involutions_of(cell_mask(m.dimension(), k)))
      if (i + 2 <= k || i >= k + 2) twins.push_back(i);
    const std::size_t joins = sum_over_darts(n, [&](Dart d) -> std::size_t {
      if (!m.is_alive(d)) return 0;
      for (const unsigned i : twins)
        if (m.alpha(i, d) < d) return 0;
      const Dart e = m.alpha(k, d);
      return e > d && forest.unite(m.cell_id(k, d), m.cell_id(k, e));
    });
    name_nodes();
    return m.cell_id_count(k) - joins;
  }
  const std::vector<unsigned> alphas = involutions_of(mask);
  forest.reset(n);
  const std::size_t joins = sum_over_darts(n, [&](Dart d) -> std::size_t {
    if (!m.is_alive(d)) return 0;
    std::size_t j = 0;
    for (const unsigned i : alphas) {
      const Dart e = m.alpha(i, d);
      if (e > d) j += forest.unite(d, e);
    }
    return j;
  });
  name_nodes();
  return m.dart_count() - joins;
}

}  // namespace

std::size_t parallel_count_orbits(const GMap& m, OrbitMask mask,
                                  std::vector<std::uint32_t>& parent) {
  mask &= all_alphas(m.dimension());
  const std::vector<unsigned> alphas = involutions_of(mask);
  const std::size_t n = m.capacity();
  if (alphas.empty()) return m.dart_count();
  if (alphas.size() == 1) {
    const unsigned i = alphas[0];
    return sum_over_darts(
        n, [&](Dart d) -> std::size_t { return m.is_alive(d) && d <= m.alpha(i, d); });
  }
  if (alphas.size() == 2 && alphas[1] >= alphas[0] + 2) {
    // alpha_i alpha_j is an involution: the orbit is {d, a_i d, a_j d, a_i a_j d}
    const unsigned i = alphas[0], j = alphas[1];
    return sum_over_darts(n, [&](Dart d) -> std::size_t {
      if (!m.is_alive(d)) return 0;
      const Dart x = m.alpha(i, d), y = m.alpha(j, d);
      return d <= x && d <= y && d <= m.alpha(j, x);
    });
  }
  if (alphas.size() == 2 && coarsest_numbered_dimension(m, mask) < 0) {
    const unsigned i = alphas[0], j = alphas[1];
    return sum_over_darts(n, [&](Dart d) -> std::size_t {
      return m.is_alive(d) && smallest_of_alternating_orbit(m, d, i, j);
    });
  }
  return count_by_union_find(m, mask, parent);
}

std::vector<std::size_t> parallel_cell_counts(const GMap& m, std::vector<std::uint32_t>& parent) {
  std::vector<std::size_t> counts;
  for (unsigned dim = 0; dim <= m.dimension() + 1; ++dim)
    counts.push_back(dim <= m.dimension() && m.has_cell_ids(dim)
                         ? m.cell_id_count(dim)
                         : parallel_count_orbits(m, cell_mask(m.dimension(), dim), parent));
  return counts;
}

const std::vector<std::size_t>& CellCensus::count(const GMap& m) {
  const auto changes = m.changes_since(mark_);
  reused_ = known_ && changes && changes->empty() && counts_.size() == m.dimension() + 2;
  if (reused_) return counts_;
  const unsigned n = m.dimension();
  counts_.resize(n + 2);
  for (unsigned dim = 0; dim <= n; ++dim)
    counts_[dim] = m.has_cell_ids(dim) ? m.cell_id_count(dim)
                                       : parallel_count_orbits(m, cell_mask(n, dim), parent_);
  // connected components: carried over through the journal when it can tell, else counted and
  // named again
  components_incremental_ = known_ && changes && components_.update(m, *changes, counts_[n + 1]);
  if (!components_incremental_) {
    std::uint32_t label_end = 0;
    int node_dim = -1;
    // nodes of the top dimension when it is numbered: tears unsew alpha_n, which splits none
    counts_[n + 1] = count_by_union_find(m, all_alphas(n), parent_, &components_.labels(),
                                         &label_end, &node_dim, static_cast<int>(n));
    components_.named(label_end, node_dim);
  }
  known_ = true;
  mark_ = m.journal_mark();
  return counts_;
}

}  // namespace morphomap
