#pragma once
// A solid filled with hexahedra straight from its triangle or polygon soup, with no 2-map in
// between: scanned meshes (the Stanford dragon) are rarely manifold surfaces, and an inside test
// by ray parity needs only triangles, not their adjacency or orientation.

#include <cstddef>
#include <filesystem>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/voxelizer.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// What the soup voxelizer left out without refusing the soup.
struct SoupVoxelizeReport {
  std::size_t triangles = 0;   // triangles tested (faces are split into fans)
  std::size_t duplicates = 0;  // repeats of a triangle with the same corners and orientation
  std::size_t degenerate = 0;  // triangles with two equal corners
};

/// The occupancy of the solid bounded by the soup's faces (fans of triangles). A triangle
/// repeated with the same orientation counts once (a duplicated face), while one repeated with
/// opposite orientations counts twice (the wall between two solids that touch); edges may have
/// any number of faces, orientations may disagree. The soup should be closed: a ray through a
/// hole sees one crossing too few. Refuses (VoxelizeError) faces of fewer than 3 corners,
/// out-of-range indices and a soup without faces; messages name soup.source.
VoxelGrid voxelize_soup_occupancy(const PolygonSoup& soup, const VoxelizeOptions& options = {},
                                  SoupVoxelizeReport* report = nullptr);
/// voxelize_soup_occupancy, then make_hex_grid over the occupied voxels: a 3-map with positions.
GMap voxelize_soup(const PolygonSoup& soup, const VoxelizeOptions& options = {},
                   SoupVoxelizeReport* report = nullptr);
/// read_polygon_soup + voxelize_soup; errors name the file.
GMap voxelize_soup_file(const std::filesystem::path& file, const VoxelizeOptions& options = {},
                        SoupVoxelizeReport* report = nullptr);

}  // namespace morphomap
