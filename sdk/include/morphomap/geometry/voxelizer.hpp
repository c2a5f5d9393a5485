#pragma once
// A closed surface filled with hexahedra: a voxel grid over the surface's bounding box, a voxel
// kept when its centre is inside the surface, then make_hex_grid over the kept voxels.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

enum class InsideTest : std::uint8_t {
  /// Parity of the crossings of rays along +x, +y and +z, rows of voxel centres at a time (fast);
  /// where the three disagree (a ray met a flaw of the surface: a hole, a crack between two
  /// triangles) the winding number below decides, so a flawed ray does not fill its row with a
  /// rod outside. Rays that meet an edge or a vertex exactly are
  /// resolved by a top-left rule, so a point is never counted twice on a shared edge.
  ray_parity,
  /// Generalized winding number (sum of solid angles / 4 pi) per voxel centre, > 1/2 is inside:
  /// slower (every triangle for every voxel), a cross-check for the ray test.
  winding_number,
};

struct VoxelizeOptions {
  /// Voxels along the longest side of the bounding box (cubic voxels).
  unsigned resolution = 32;
  /// When positive, the voxel edge length instead of `resolution`.
  float voxel_size = 0.0f;
  InsideTest test = InsideTest::ray_parity;
  /// Keep only the largest set of voxels connected through faces: at a coarse resolution thin
  /// parts (a scanned dragon's claws) come out as islands or touch the body along an edge only.
  bool largest_component_only = false;
};

/// The voxel grid: centred on the bounding box, which it covers.
struct VoxelGrid {
  unsigned width = 0, height = 0, depth = 0;
  glm::vec3 origin{0.0f};
  float voxel_size = 0.0f;
  std::vector<std::uint8_t> occupied;  // width * height * depth flags, x fastest
  std::size_t count() const;
  /// Clears every voxel outside the largest face-connected set (ties: the one met first in voxel
  /// order); returns how many were cleared.
  std::size_t keep_largest_component();
};

/// Raised for a surface that cannot be voxelized (open, not a 2-map, no positions).
class VoxelizeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The occupancy of a closed 2-map with positions (faces are split into triangle fans). Refuses
/// an open surface (alpha_2-free darts), naming a boundary edge. `what` names the surface in
/// messages (a file name).
VoxelGrid voxelize_occupancy(const GMap& surface, const VoxelizeOptions& options = {},
                             const std::string& what = "surface");
/// voxelize_occupancy, then make_hex_grid with the occupied voxels: a 3-map with positions.
GMap voxelize_surface(const GMap& surface, const VoxelizeOptions& options = {},
                      const std::string& what = "surface");
/// import_surface_mesh + voxelize_surface; errors name the file.
GMap voxelize_mesh_file(const std::filesystem::path& file, const VoxelizeOptions& options = {},
                        const SurfaceBuildOptions& build = {});

}  // namespace morphomap
