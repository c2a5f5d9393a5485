#pragma once
// Removing cells of any dimension from a map, as free functions over the kernel's public
// sew/unsew (so cell ids and attributes stay consistent without reaching into the storage).

#include <cstddef>
#include <span>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

struct RemovedCells {
  std::size_t cells = 0;  // distinct cells removed
  std::size_t darts = 0;  // darts removed with them
  /// What the unsews that cut the cells loose split, in order (the pieces that were then
  /// removed included): cells_of_splits() tells which cells of a dimension are new or changed.
  std::vector<CellSplit> splits;
};

/// Removes the `dim`-cells of `cells` (one dart each; several darts of one cell remove it once).
/// A dim-cell is the orbit of every alpha but alpha_dim, so it touches the rest of the map only
/// through alpha_dim: every such link is unsewn (GMap::unsew, which splits the neighbours' cells it
/// disconnects and copies their values into the new pieces), then the cell's darts are removed
/// with their cells and values. For dim = n (a face of a 2-map, a volume of a 3-map) the
/// neighbours keep closed cells and gain a boundary; for dim < n the (dim+1)-cells that held the
/// removed cell are left open along alpha_dim (an edge removed from a 2-map leaves its faces
/// alpha_1-free where it was). The result is a valid G-map. Throws TopologyError, touching
/// nothing, when dim exceeds the map's dimension or a dart is not alive.
RemovedCells remove_cells(GMap& map, unsigned dim, std::span<const Dart> cells);

}  // namespace morphomap
