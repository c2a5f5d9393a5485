#pragma once
// A polygon soup (positions + faces as vertex index lists) and the builder that turns it into a
// 2-map: the common ground of every surface source (mesh files, OpenMesh meshes, primitives).

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The name of the face colour attribute (glm::vec3, or glm::vec4 when the source has alpha).
inline const std::string kColorAttribute = "color";

/// Raised when a surface cannot become a 2-map; the message names the source, the element
/// (indices and positions) and the rule it breaks.
class MeshImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PolygonSoup {
  std::string source = "<memory>";  // a file name or a description, for messages
  std::vector<glm::vec3> positions;
  /// Face f is face_vertices[face_offsets[f] .. face_offsets[f + 1]); starts with one 0.
  std::vector<std::uint32_t> face_offsets{0};
  std::vector<std::uint32_t> face_vertices;
  /// Empty, or one RGBA colour (components in [0, 1]) per face.
  std::vector<glm::vec4> face_colors;

  std::size_t face_count() const { return face_offsets.size() - 1; }
  std::span<const std::uint32_t> face(std::size_t f) const {
    return std::span<const std::uint32_t>(face_vertices)
        .subspan(face_offsets[f], face_offsets[f + 1] - face_offsets[f]);
  }
  std::uint32_t add_vertex(const glm::vec3& p) {
    positions.push_back(p);
    return static_cast<std::uint32_t>(positions.size() - 1);
  }
  void add_face(std::span<const std::uint32_t> vertices) {
    face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
    face_offsets.push_back(static_cast<std::uint32_t>(face_vertices.size()));
  }
  void add_face(std::initializer_list<std::uint32_t> vertices) {
    add_face(std::span<const std::uint32_t>(vertices.begin(), vertices.size()));
  }
};

struct SurfaceBuildOptions {
  /// A vertex whose faces form several fans (a bow-tie) is refused by default; when true each fan
  /// becomes a vertex cell of its own, all at the vertex's position (what a G-map can represent).
  bool split_nonmanifold_vertices = false;
  /// Treat vertices with exactly equal positions as one vertex (for soups that repeat corners).
  /// STL needs no welding: OpenMesh's STL reader already joins equal corners.
  bool weld_equal_positions = false;
};

/// What the builder noticed without refusing the surface.
struct SurfaceBuildReport {
  std::size_t unused_vertices = 0;     // soup vertices no face refers to (left out of the map),
                                       // welded ones included
  std::size_t boundary_edges = 0;      // edges with one face (their darts stay alpha_2-free)
  std::size_t inconsistent_edges = 0;  // edges whose two faces run the same way (orientation
                                       // flips; fine for a G-map, but the surface is not oriented)
  std::size_t split_vertices = 0;      // non-manifold vertices split into fans (option above)
  bool colors = false;                 // a face colour attribute was created
};

/// A 2-map of the soup: 2k darts per k-gon, alpha_2 sewn across every edge with two faces, one
/// vertex cell per vertex (per fan), the "position" attribute on vertices and, if the soup has
/// colours, a "color" attribute on faces (vec3, or vec4 when some alpha is not 1).
/// Refuses (MeshImportError): faces with fewer than 3 corners, out-of-range indices, a face that
/// visits a vertex twice, an edge with more than two faces, a vertex with several fans.
GMap make_surface_from_polygons(const PolygonSoup& soup, const SurfaceBuildOptions& options = {},
                                SurfaceBuildReport* report = nullptr);

}  // namespace morphomap
