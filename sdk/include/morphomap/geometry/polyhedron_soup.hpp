#pragma once
// A volumetric mesh given as polyhedra (each a closed set of polygonal faces over shared vertex
// indices) and the builder that turns it into a 3-map: alpha_2 joins the faces of one polyhedron
// along their edges, alpha_3 joins two polyhedra along a face they share.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

struct PolyhedronSoup {
  std::string source = "<memory>";
  std::vector<glm::vec3> positions;
  /// Every face of every polyhedron: face f = face_vertices[face_offsets[f] .. face_offsets[f+1]).
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<std::uint32_t> face_vertices;
  /// Polyhedron c = faces [cell_offsets[c], cell_offsets[c + 1]).
  std::vector<std::uint32_t> cell_offsets{0};

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::size_t cell_count() const { return cell_offsets.size() - 1; }
  std::uint32_t add_vertex(const glm::vec3& p) {
    positions.push_back(p);
    return static_cast<std::uint32_t>(positions.size() - 1);
  }
  /// Adds a face to the polyhedron being written; end_cell() closes the polyhedron.
  void add_face(std::initializer_list<std::uint32_t> vertices) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
  }
  void end_cell() { cell_offsets.push_back(static_cast<std::uint32_t>(face_count())); }

  /// A hexahedron with corners numbered as make_hex_grid does: corner bx + 2 by + 4 bz.
  void add_hexahedron(const std::array<std::uint32_t, 8>& v);
  /// A triangular prism: bottom triangle v[0..2], top triangle v[3..5] (v[i + 3] above v[i]).
  void add_prism(const std::array<std::uint32_t, 6>& v);
  void add_tetrahedron(const std::array<std::uint32_t, 4>& v);
};

struct VolumeBuildOptions {
  /// A vertex where polyhedra meet without a face path between them (two cubes touching at a
  /// corner or along an edge) is refused by default; when true it becomes one vertex cell per
  /// group of polyhedra, all at the vertex's position.
  bool split_nonmanifold_vertices = false;
};

/// A 3-map of the polyhedra, with one vertex cell per vertex and the "position" attribute.
/// Refuses (MeshImportError, naming the polyhedron, face or vertex and the rule): polyhedra that
/// are not closed (an edge of one polyhedron not on exactly two of its faces), a face shared by
/// more than two polyhedra, two polyhedra sharing a vertex set with different polygons, faces
/// visiting a vertex twice.
GMap make_volume_from_polyhedra(const PolyhedronSoup& soup, const VolumeBuildOptions& options = {});

}  // namespace morphomap
