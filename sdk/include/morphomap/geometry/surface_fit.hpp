#pragma once
// A voxel solid fitted to the surface it was made from
// (docs/design/0032-solids-on-their-surface.md): the vertices of its boundary faces (free for
// alpha_3) move onto the closest point of the source, are spread out along it by projected
// smoothing steps, the move spreads a few rings into the interior (Jacobi smoothing of the
// displacement), and any vertex whose move would flatten or fold a hexahedron is moved less, until
// every hexahedron keeps a tenth of its voxel's volume. Only positions change; the topology (and so
// every crack face, an internal face) stays.

#include <cstddef>

#include "morphomap/geometry/closest_point.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

struct SurfaceFitOptions {
  /// Steps that move each boundary vertex halfway to the mean of its boundary neighbours and back
  /// onto the source, spreading out the closest points of a staircase (0: closest points only).
  unsigned spread_iterations = 6;
  /// Jacobi steps that spread the boundary's displacement inward (0: interior vertices stay).
  unsigned relax_iterations = 6;
  /// A hexahedron is flattened when its volume (six tetrahedra) falls below this fraction of its
  /// volume before the fit; the moves of its vertices are then shortened.
  double min_volume_ratio = 0.1;
  /// Halvings of a folding vertex's move before it is cancelled altogether.
  unsigned backoff_steps = 5;
};

struct SurfaceFitReport {
  std::size_t boundary_vertices = 0;  // vertex cells on a face free for alpha_3
  std::size_t relaxed_vertices = 0;   // interior vertex cells that moved
  std::size_t held_back = 0;          // vertex cells whose move was shortened to keep volumes valid
  double max_boundary_distance = 0.0;  // farthest boundary vertex from the source, after the fit
};

/// Moves the vertex "position"s of a 3-map (a solid of hexahedra from a voxelizer) onto `source`.
/// Throws std::invalid_argument for a map that is not a 3-map with positions.
SurfaceFitReport fit_to_surface(GMap& solid, const TriangleLocator& source,
                                const SurfaceFitOptions& options = {});

}  // namespace morphomap
