#pragma once
// The current map as a flat polygon mesh (an OpenMesh SurfaceMesh), for viewers and mesh files.
//
// One mesh vertex per vertex cell that lies on an exported face, so a seam that an unsew opened
// shows as separate vertices; one mesh face per exported 2-cell. Faces are oriented
// consistently across edges where the surface allows it (a breadth-first walk over the faces),
// and closed pieces (a torus, the boundary of a volume) face outward.
//
// The extraction is an object kept from frame to frame: rebuild() after the topology changed,
// refresh_positions() otherwise, which only copies the position of each vertex cell (no
// allocation, no topology work). Every mapping is a flat array. The OpenMesh mesh itself is made
// on first use after a rebuild (mesh(), vertex_cells(), duplicated_vertices()): the OBJ, PLY and
// VTK writers read the flat arrays only, so a frame after a tear does not pay for it.

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morphomap/geometry/surface_mesh.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap {

/// The axis a mesh file's "up" is. MorphoMap's maps, like Blender and ParaView, are Z-up.
enum class UpAxis : std::uint8_t {
  z,  ///< positions as they are
  y,  ///< (x, y, z) written as (x, z, -y): a rotation, so faces keep their orientation (Maya,
      ///< Houdini, glTF and Unity read Y up; Blender's importers turn it back with their defaults)
};

/// A position or a normal as a file with that up axis holds it.
inline glm::vec3 exported_direction(const glm::vec3& v, UpAxis up) {
  return up == UpAxis::y ? glm::vec3(v.x, v.z, -v.y) : v;
}

struct MeshExportOptions {
  /// 3-maps: export every face (each 2-cell once, interior ones included) rather than only the
  /// boundary faces (those free for alpha_3). A mesh of interior faces is non-manifold, so
  /// OpenMesh refuses some of them: those get vertices of their own (see duplicated_vertices()).
  bool all_faces = false;
  /// Carry the face colour attribute ("color", vec3 or vec4) when the map has one.
  bool colors = true;
  /// Positions (and the OBJ writer's normals) turned for a file that wants Y up.
  UpAxis up_axis = UpAxis::z;
};

class MeshExtraction {
 public:
  explicit MeshExtraction(MeshExportOptions options = {});

  /// Connectivity, positions and colours from the map (a 2-map or a 3-map with the vertex
  /// "position" attribute). Scratch arrays are kept, so repeated rebuilds do not reallocate.
  void rebuild(const GMap& map);
  /// Positions only, for a map whose topology is the one of the last rebuild.
  void refresh_positions(const GMap& map);

  /// OpenMesh's mesh of the faces (made now if it was not since the last rebuild).
  const SurfaceMesh& mesh() const;
  const MeshExportOptions& options() const { return options_; }
  /// Mesh face f -> the dart it came from: a dart of the exported side of the 2-cell, positive in
  /// the chosen orientation; the face's corners are the darts (alpha_1 alpha_0)^k of it.
  std::span<const Dart> face_darts() const { return face_darts_; }
  /// Mesh face f's vertices in the order of its darts from face_darts()[f] (the order a file
  /// lists them in, so per-corner values of the darts line up with them): always the vertex
  /// cell's shared vertex (below shared_vertex_count()), also where OpenMesh's mesh holds the face
  /// with copies, so a file written from them keeps the map's connectivity (a crack meeting the
  /// surface at one vertex stays one piece).
  std::span<const std::uint32_t> face_corners(std::size_t f) const {
    return std::span<const std::uint32_t>(corner_vertices_)
        .subspan(corner_offsets_[f], corner_offsets_[f + 1] - corner_offsets_[f]);
  }
  /// The first corner of face f in the numbering of all faces' corners (face_corners one after
  /// the other); corner_count() in all.
  std::size_t first_corner(std::size_t f) const { return corner_offsets_[f]; }
  std::size_t corner_count() const { return corner_vertices_.size(); }
  /// Per face corner (in that numbering), its dart of `map` (the map the extraction was built
  /// from): the corners of face f are the darts (alpha_1 alpha_0)^k of face_darts()[f], so
  /// per-corner values on the darts (uv, normal) line up with face_corners(f).
  void corner_darts(const GMap& map, std::vector<Dart>& out) const;
  /// Mesh faces: one per exported 2-cell (face_darts()).
  std::size_t face_count() const { return face_darts_.size(); }
  /// Mesh vertex i -> its vertex cell id, the copies of duplicated_vertices() included (this makes
  /// OpenMesh's mesh; the writers use shared_vertex_cells()).
  std::span<const std::uint32_t> vertex_cells() const;
  /// Shared mesh vertex i (below shared_vertex_count()) -> its vertex cell id.
  std::span<const std::uint32_t> shared_vertex_cells() const { return shared_cells_; }
  /// Shared mesh vertex i -> its position, with the options' up axis.
  std::span<const glm::vec3> shared_positions() const { return shared_positions_; }
  /// Face f's colour (RGBA; alpha 1 for RGB colours), when has_colors().
  glm::vec4 face_color(std::size_t f) const { return face_colors_[f]; }
  /// Extra mesh vertices made for faces OpenMesh refused to join to their neighbours (a face that
  /// meets one vertex cell twice, a non-orientable strip, a non-manifold edge or vertex). They
  /// come after the shared ones, and face_corners() does not name them.
  std::size_t duplicated_vertices() const;
  /// Mesh vertices 0 .. shared_vertex_count(): one per vertex cell on an exported face, what the
  /// mesh files write.
  std::size_t shared_vertex_count() const { return shared_cells_.size(); }
  /// Faces left out because their darts do not close a polygon (alpha_0 or alpha_1 free).
  std::size_t open_faces() const { return open_faces_; }
  bool has_colors() const { return colors_ != ColorKind::none; }
  bool colors_have_alpha() const { return colors_ == ColorKind::rgba; }

 private:
  enum class ColorKind : std::uint8_t { none, rgb, rgba };
  void select_faces(const GMap& map);
  void orient_faces(const GMap& map);
  void face_outward(const GMap& map, std::size_t first_face);
  Dart surface_neighbour(const GMap& map, Dart d) const;
  void build_tables(const GMap& map);
  void make_openmesh() const;

  MeshExportOptions options_;
  std::vector<Dart> face_darts_;
  std::vector<std::uint32_t> shared_cells_;
  std::vector<glm::vec3> shared_positions_;
  std::vector<glm::vec4> face_colors_;  // per face, with colours
  std::vector<std::uint32_t> mesh_vertex_of_cell_;
  std::vector<std::int8_t> sign_;       // per dart: 0 not exported, 1 / -1 its orientation class
  std::vector<std::uint8_t> exported_;  // per dart: on an exported face
  std::vector<Dart> queue_;
  std::vector<std::uint32_t> corner_offsets_{0}, corner_vertices_;
  bool built_ = false;
  // OpenMesh's mesh, made from the tables above by mesh() (a cache: const users make it)
  mutable bool mesh_current_ = false;
  mutable SurfaceMesh mesh_;
  mutable std::vector<std::uint32_t> vertex_cells_;       // shared cells, then the copies'
  mutable std::vector<std::uint32_t> duplicate_sources_;  // per copy: the shared vertex it copies
  mutable std::vector<OpenMesh::VertexHandle> corners_;
  mutable std::size_t duplicated_ = 0;
  std::size_t open_faces_ = 0;
  ColorKind colors_ = ColorKind::none;
};

/// Brings `extraction` to `map` for this frame: positions only while `stamp` says the map's
/// topology is the one the extraction was built from, a rebuild otherwise (and `stamp` then names
/// the new topology). Returns whether it rebuilt.
inline bool follow_map(MeshExtraction& extraction, TopologyStamp& stamp, const GMap& map) {
  if (stamp.matches(map)) {
    extraction.refresh_positions(map);
    return false;
  }
  extraction.rebuild(map);
  stamp = TopologyStamp(map);
  return true;
}

/// Raised when a map cannot be exported or a file cannot be written; names the file or attribute.
class MeshExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes the extraction's mesh to a file of the extension's format with face colours when it has
/// them: .obj by ObjText (the colours in a .mtl beside the file; with `map`, the map the extraction
/// was built or refreshed from, also its darts' "uv" and "normal" as vt and vn), .off, .ply and
/// .stl through OpenMesh's writers.
void write_mesh_file(const MeshExtraction& extraction, const std::filesystem::path& file,
                     const GMap* map = nullptr);
/// Extraction + write in one call.
void export_surface_mesh(const GMap& map, const std::filesystem::path& file,
                         const MeshExportOptions& options = {});

}  // namespace morphomap
