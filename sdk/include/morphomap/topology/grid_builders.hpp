#pragma once
// Regular grids written directly into the involution arrays (no face-by-face sewing):
// a W x H quad grid as a 2-map and a W x H x D hexahedral grid (or any subset of its voxels)
// as a 3-map, both with a "position" attribute on vertices.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The name of the vertex position attribute (glm::vec3) that builders create.
inline const std::string kPositionAttribute = "position";

struct QuadGridOptions {
  unsigned width = 1;   // quads along x
  unsigned height = 1;  // quads along y
  glm::vec3 origin{0.0f};
  glm::vec3 cell_size{1.0f, 1.0f, 0.0f};  // x and y spacing; the grid lies in z = origin.z
};

/// A W x H grid of quads: 8 darts per quad, alpha_2 sewn between neighbours, one vertex cell per
/// grid point with its position. Quad (x, y) owns darts [8 (y W + x), 8 (y W + x) + 8).
GMap make_quad_grid(const QuadGridOptions& options);
GMap make_quad_grid(unsigned width, unsigned height);

struct HexGridOptions {
  unsigned width = 1, height = 1, depth = 1;  // voxels along x, y, z
  glm::vec3 origin{0.0f};
  glm::vec3 cell_size{1.0f};
  /// Optional: width * height * depth flags (x fastest); only voxels with a non-zero flag become
  /// hexahedra. Empty means every voxel.
  std::vector<std::uint8_t> occupied;
};

/// Hexahedra (48 darts each) for the occupied voxels, alpha_3 sewn between face neighbours,
/// one vertex cell per vertex orbit with its grid point's position. Hexahedra are numbered in voxel
/// order. A grid point where occupied voxels meet only along an edge or at a corner is several
/// vertex orbits, each its own vertex cell (numbered consecutively, in grid point order); with
/// every voxel occupied, vertex ids are the grid point numbers.
GMap make_hex_grid(const HexGridOptions& options);
GMap make_hex_grid(unsigned width, unsigned height, unsigned depth);

}  // namespace morphomap
