#pragma once
// What a batch of sews and unsews did to the cells, from the records the kernel returns
// (GMap::unsew's CellSplit, GMap::sew's CellMerge): the topological modifiers report the cells
// they created from these instead of scanning the map before and after.

#include <span>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// Which cells of a batch of splits to report.
enum class SplitPieces {
  split_off,  // the new pieces only (the cells an unsew created)
  all,        // the new pieces and the cells they were split from (the cells a removal changed)
};

/// The `dim`-cells that `splits` (in the order they happened, over any number of unsews) made,
/// and with SplitPieces::all the cells they were cut from, that are still in the map: each once,
/// by its smallest dart, in ascending order, appended to `out`. Costs the size of those cells.
void cells_of_splits(const GMap& map, unsigned dim, std::span<const CellSplit> splits,
                     SplitPieces pieces, std::vector<Dart>& out);

}  // namespace morphomap
