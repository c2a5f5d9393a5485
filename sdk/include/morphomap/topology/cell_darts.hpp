#pragma once
// One dart per cell of one dimension, the smallest, kept up to date from the map's change journal
// (GMap::changes_since): after a frame that tore k links a sync walks only the cells those links
// touch, so per-frame code can go from a cell id to its darts without a pass over the map. When
// the journal cannot tell (another epoch: a rebuilt, compacted or copied map) the table is
// recomputed by one data-parallel pass. Either way the table is the same: the smallest dart of
// every cell, so results that start from it do not depend on how it was brought up to date.

#include <cstdint>
#include <span>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class CellDarts {
 public:
  /// Brings the table up to date with `map`, whose cells of `dim` must be numbered
  /// (std::logic_error otherwise).
  void sync(const GMap& map, unsigned dim);

  /// The smallest dart of cell `cell` as of the last sync, or kNoDart for an id not in use then.
  Dart dart_of(const GMap& map, std::uint32_t cell) const {
    if (cell >= darts_.size()) return kNoDart;
    const Dart d = darts_[cell];
    return d != kNoDart && map.is_alive(d) && map.cell_id(dim_, d) == cell ? d : kNoDart;
  }
  /// One past the largest cell id covered.
  std::size_t size() const { return darts_.size(); }
  /// Whether the last sync recomputed the whole table (for tests and benchmarks).
  bool last_sync_was_full() const { return full_; }
  /// The cells the last sync walked again, each once, in the order the journal named them (empty
  /// after a full sync, which looked at every cell).
  std::span<const std::uint32_t> walked_cells() const { return walked_; }

 private:
  void recompute(const GMap& map);

  unsigned dim_ = 0;
  bool full_ = false;
  JournalMark mark_;
  std::vector<Dart> darts_;
  std::vector<std::uint32_t> walked_;
  std::vector<std::uint32_t> stamps_;  // per cell: the sync that last walked it
  std::uint32_t stamp_ = 0;
};

}  // namespace morphomap
