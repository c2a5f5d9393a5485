#pragma once
// A frame as the renderer needs it: the polygon soup read from the mesh file plus what the
// picture shows about its topology: the open boundary edges (edges of one face only, so a tear
// shows as an outline), every edge (for an optional wireframe) and the connected component of
// each face (for --color-by component).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/geometry/palette.hpp"
#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::render {

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // vertex indices, first < second

struct RenderMesh {
  PolygonSoup soup;
  std::vector<Edge> edges;                    // every edge once
  std::vector<Edge> boundary_edges;           // edges used by exactly one face
  std::vector<std::uint32_t> face_component;  // per face; components numbered by first face
  std::uint32_t component_count = 0;
};

/// Edges and components of a soup (faces sharing a vertex index are connected).
RenderMesh make_render_mesh(PolygonSoup soup);
/// read_polygon_soup (OpenMesh's readers) + make_render_mesh; errors name the file.
RenderMesh load_render_mesh(const std::filesystem::path& file);

struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  bool empty = true;
  void add(const glm::vec3& p);
  void add(const Bounds& b);
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 extent() const { return max - min; }
};

/// The box around the vertices that faces use (stray unused vertices do not move the camera).
Bounds mesh_bounds(const PolygonSoup& soup);

enum class ColorBy { cluster, component, face };
ColorBy parse_color_by(const std::string& text);  // throws std::invalid_argument naming choices

/// The palette shared with exporters (morphomap/geometry/palette.hpp).
using morphomap::palette_color;

/// The material name of the faces a crack opened, and the colour the renderer gives them.
inline const std::string kCrackMaterial = "crack";
inline constexpr glm::vec3 kCrackColor{1.0f, 0.95f, 0.75f};  // a pale cream: no palette hue

/// One RGB colour per face:
/// - component: the palette colour of the face's connected component;
/// - face: the file's face colours (a neutral grey when it has none);
/// - cluster: faces with the same file colour form a cluster (exporters colour faces by cluster),
///   each cluster gets a palette colour, so near-identical cluster colours still read apart.
/// When the mesh has no face colours, face and cluster fall back to component and *note says so.
/// Faces of the material kCrackMaterial take kCrackColor in every mode.
std::vector<glm::vec3> face_colors(const RenderMesh& mesh, ColorBy by, std::string* note = nullptr);

}  // namespace morphomap::render
