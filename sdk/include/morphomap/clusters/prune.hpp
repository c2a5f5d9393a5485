#pragma once
// Keeping the clusters true to the map after a modifier removes cells or merges them.

#include <cstddef>

#include "morphomap/clusters/clusters.hpp"

namespace morphomap {

class GMap;

/// Drops from every cluster the cell ids that no live dart of `map` carries any more (cells
/// removed, or merged into another by a sew), keeping the weights of the memberships that stay,
/// then rebuilds the neighbour pairs. Returns the memberships dropped (0: nothing touched). A
/// modifier that frees cell ids calls it before the ids can be handed out again, or a new cell
/// given a recycled id would look like a member of the dead cell's clusters.
std::size_t prune_dead_cells(Clusters& clusters, GMap& map);

}  // namespace morphomap
