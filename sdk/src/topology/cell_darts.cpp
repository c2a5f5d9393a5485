#include "morphomap/topology/cell_darts.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kCellGrain = 16384;
}  // namespace

void CellDarts::recompute(const GMap& map) {
  const std::size_t cells = map.cell_id_capacity(dim_);
  const std::size_t n = map.capacity();
  darts_.assign(cells, kNoDart);
  // the minimum is the same whatever order the threads write in
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, kCellGrain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const auto x = static_cast<Dart>(i);
          if (!map.is_alive(x)) continue;
          std::atomic_ref<Dart> slot(darts_[map.cell_id(dim_, x)]);
          Dart seen = slot.load(std::memory_order_relaxed);
          while (x < seen && !slot.compare_exchange_weak(seen, x, std::memory_order_relaxed)) {
          }
        }
      });
}

void CellDarts::sync(const GMap& map, unsigned dim) {
  if (!map.has_cell_ids(dim))
    throw std::logic_error("cell darts: the cells of dimension " + std::to_string(dim) +
                           " are not numbered; call enable_cell_ids first");
  const auto changes = dim == dim_ ? map.changes_since(mark_) : std::nullopt;
  dim_ = dim;
  walked_.clear();
  full_ = !changes;
  if (full_) {
    recompute(map);
    mark_ = map.journal_mark();
    return;
  }
  if (changes->empty()) return;
  // Only cells holding a dart of a changed link can have gained or lost darts: the pieces of a
  // split each hold one, and so does a merged cell; and a link of alpha_dim changes no cell of
  // dim (its orbit leaves alpha_dim out). Ids freed by a merge keep a stale entry, which
  // dart_of() rejects because that dart's cell id is no longer theirs.
  const std::size_t cells = map.cell_id_capacity(dim);
  darts_.resize(cells, kNoDart);
  stamps_.resize(cells, 0);
  if (++stamp_ == 0) {  // wrapped: no stale stamp may look current
    std::fill(stamps_.begin(), stamps_.end(), 0);
    stamp_ = 1;
  }
  const OrbitMask mask = cell_mask(map.dimension(), dim);
  for (const LinkChange& c : *changes) {
    if (c.alpha == dim) continue;
    for (const Dart z : {c.a, c.b}) {
      if (!map.is_alive(z)) continue;
      const std::uint32_t cell = map.cell_id(dim, z);
      if (stamps_[cell] == stamp_) continue;
      stamps_[cell] = stamp_;
      Dart smallest = z;
      foreach_dart_of_orbit(map, z, mask, [&](Dart x) { smallest = std::min(smallest, x); });
      darts_[cell] = smallest;
      walked_.push_back(cell);
    }
  }
  mark_ = map.journal_mark();
}

}  // namespace morphomap
