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

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The name of the face colour attribute (glm::vec3, or glm::vec4 when the source has alpha).
inline const std::string kColorAttribute = "color";
/// Per dart, the texture coordinate (glm::vec2) and the normal (glm::vec3) of the face corner it
/// sits at: a dart belongs to one face and one vertex, so an unsew that splits the vertex leaves
/// each lip with the values of its own faces' corners.
inline const std::string kUvAttribute = "uv";
inline const std::string kNormalAttribute = "normal";
/// Per vertex cell (std::uint32_t), the index of the source's vertex it came from (file order), so
/// point i of a cache of that mesh can be matched to it; the pieces of a split vertex share it.
inline const std::string kSourceVertexAttribute = "source_vertex";
/// Per vertex cell (glm::vec4, RGBA in [0, 1]), the source's per-vertex colour (OBJ `v x y z r g
/// b`, PLY vertex red/green/blue/alpha, COFF): a vertex that an unsew splits gives each piece a
/// copy, so both lips keep the colour.
inline const std::string kVertexColorAttribute = "vertex_color";
/// A face of a soup without a material (PolygonSoup::face_materials).
inline constexpr std::uint32_t kNoMaterial = 0xffffffffu;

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
  /// Empty, or one RGBA colour (components in [0, 1]) per vertex (aligned with positions).
  std::vector<glm::vec4> vertex_colors;
  /// Empty, or one per corner (aligned with face_vertices): texture coordinates and normals (OBJ
  /// vt and vn; a corner without one in a file that has some gets zeros).
  std::vector<glm::vec2> corner_uvs;
  std::vector<glm::vec3> corner_normals;
  /// Empty, or one per face: an index into material_names, or kNoMaterial.
  std::vector<std::uint32_t> face_materials;
  std::vector<std::string> material_names;
  std::string material_library;  // OBJ mtllib, as the file names it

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
/// vertex cell per vertex (per fan), the "position" and "source_vertex" attributes on vertices,
/// "uv" and "normal" on darts when the soup has them per corner, "vertex_color" on vertices when
/// it has vertex colours and, if the soup has face colours, a "color" attribute on faces (vec3, or
/// vec4 when some alpha is not 1).
/// Refuses (MeshImportError): faces with fewer than 3 corners, out-of-range indices, a face that
/// visits a vertex twice, an edge with more than two faces, a vertex with several fans.
GMap make_surface_from_polygons(const PolygonSoup& soup, const SurfaceBuildOptions& options = {},
                                SurfaceBuildReport* report = nullptr);

}  // namespace morphomap
