#pragma once
// Internal to the geometry builders: how the darts of a face soup are laid out, and the few
// steps the polygon (2-map) and polyhedron (3-map) builders share.
//
// Corner c of a soup (face_vertices[c], a vertex of face f, the j-th of its k corners) owns the
// two darts of the edge from that vertex to the next corner's: dart 2c at the corner's vertex and
// dart 2c + 1 at the next one. So a face of k corners has 2k consecutive darts, alpha_0 pairs
// 2c <-> 2c + 1 and alpha_1 pairs 2c + 1 with the first dart of the next corner.

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap::geometry_detail {

inline constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();

/// "(x, y, z)" with enough digits to find the point in a file.
std::string describe_point(const glm::vec3& p);

/// Index of the face that holds corner c (face_offsets is sorted, face f = [offsets[f],
/// offsets[f+1])).
std::uint32_t face_of_corner(std::span<const std::uint32_t> face_offsets, std::uint32_t corner);

/// Writes alpha_0 and alpha_1 of every face (darts [2 offsets[f], 2 offsets[f+1]) already exist).
void link_face_cycles(GMap& map, std::span<const std::uint32_t> face_offsets);

/// Per dart, the soup vertex it sits at.
std::vector<std::uint32_t> dart_vertices(std::span<const std::uint32_t> face_offsets,
                                         std::span<const std::uint32_t> face_vertices);

/// One side of an edge: the corner whose edge it is, under the key of the unordered vertex pair.
struct EdgeSide {
  std::uint64_t key;
  std::uint32_t corner;
};
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b);

/// Links alpha_i between the sides of one edge held by corners c1 and c2, dart to dart at the
/// same vertex (whatever the faces' orientations). Returns true when the two sides run the same
/// way (the faces are inconsistently oriented there).
bool link_sides(std::span<Dart> alpha, std::span<const std::uint32_t> dart_vertex, std::uint32_t c1,
                std::uint32_t c2);

/// Numbers the orbits over `mask` in dart order: cell_of[d] receives the orbit number. Returns
/// the number of orbits. The map must be fully linked for the involutions in `mask`.
std::uint32_t number_orbits(const GMap& map, OrbitMask mask, std::vector<std::uint32_t>& cell_of);

/// The first soup vertex whose darts fall into more than one orbit (a vertex the builder would
/// have to split), or kUnassigned.
std::uint32_t find_split_vertex(std::span<const std::uint32_t> dart_vertex,
                                std::span<const std::uint32_t> cell_of, std::size_t vertex_count);

}  // namespace morphomap::geometry_detail
