#pragma once
// The inside test shared by voxelize_occupancy (a closed 2-map) and voxelize_soup_occupancy (a
// triangle soup): neither needs the triangles to be consistently oriented or to form a manifold.

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/geometry/voxelizer.hpp"

namespace morphomap::geometry_detail {

using Triangle = std::array<glm::dvec3, 3>;

/// A grid centred on the triangles' bounding box with the voxels whose centre is inside them
/// (options.test); throws VoxelizeError naming `what` for no triangle or a degenerate box.
VoxelGrid voxelize_triangles(const std::vector<Triangle>& triangles, const VoxelizeOptions& options,
                             const std::string& what);

/// make_hex_grid over the occupied voxels; refuses an empty grid.
GMap hex_grid_of(VoxelGrid grid, const std::string& what);

}  // namespace morphomap::geometry_detail
