#pragma once
// The per-frame geometry a viewer or an exporter uploads: flat arrays, positions every frame,
// connectivity rebuilt only where the topology changed.
//
// A 2-map's faces, or a 3-map's boundary (the sides of 2-cells free for alpha_3: the outside of
// the solid and every face a crack exposed), each a polygon of vertex cell ids; mesh vertex i is
// vertex cell i (an id no live dart carries, or an interior vertex of a solid, is a vertex no face
// uses), so a seam that an unsew opened shows as separate vertices and no index remapping is
// needed. A 2-map's faces are oriented consistently where the surface allows it; a 3-map's each
// face away from the volume it bounds (docs/design/0036-flat-mesh-for-volumes.md). MeshExtraction
// (mesh_export.hpp) builds an OpenMesh mesh for files; this is the flat, per-frame counterpart:
// after a batch of unsews, update() rewrites only the corners the unsews moved to a new vertex and
// appends the faces an alpha_3 unsew exposed (it reads them off the map's change journal); copying
// positions is data-parallel.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class FlatMesh {
 public:
  /// Faces, corners and positions from a 2-map or a 3-map with the vertex "position" attribute;
  /// throws MeshExportError (mesh_export.hpp) otherwise. Faces whose darts do not close are left
  /// out. A 3-map's faces come in dart order (of each face's first dart).
  void rebuild(const GMap& map);
  /// After unsews only (the change journal says which links broke since the last rebuild or
  /// update; alpha_2 on a 2-map, alpha_3 on a 3-map): the faces an alpha_3 unsew
  /// exposed are appended, the corners around the unlinked darts get their vertices' new ids, then
  /// positions are copied. Rebuilds after any other change, or when the journal cannot tell.
  /// Returns true when it patched rather than rebuilt.
  bool update(const GMap& map);
  /// Positions only (the topology is the one of the last rebuild or update).
  void refresh_positions(const GMap& map);

  /// Per vertex cell id.
  std::span<const glm::vec3> positions() const { return positions_; }
  /// Face f has corners corners()[face_offsets()[f] .. face_offsets()[f + 1]), vertex cell ids.
  std::span<const std::uint32_t> face_offsets() const { return face_offsets_; }
  std::span<const std::uint32_t> corners() const { return corners_; }
  /// Face f's first corner dart; corner k is (alpha_1 alpha_0)^k of it.
  std::span<const Dart> face_darts() const { return face_darts_; }
  std::size_t face_count() const { return face_darts_.size(); }
  /// The corner slots (indices into corners()) the last update() rewrote, each once; after a
  /// rebuild, empty (every corner is new).
  std::span<const std::uint32_t> updated_corners() const { return updated_slots_; }
  /// The faces from this one on were appended by the last update() (face_count() when it
  /// appended none; 0 after a rebuild).
  std::size_t first_appended_face() const { return first_appended_; }

 private:
  static constexpr std::uint32_t kNoSlot = ~std::uint32_t{0};
  std::size_t reset_faces(const GMap& map);
  void orient_and_collect(const GMap& map);
  // 3-maps (flat_mesh_volume.cpp)
  void orient_volume(const GMap& map, Dart d);
  void collect_boundary(const GMap& map);
  bool append_exposed_face(const GMap& map, Dart d);
  // both
  void add_face(const GMap& map, Dart f);
  bool patch_vertices(const GMap& map, std::span<const LinkChange> changes);
  std::uint32_t slot_of(const GMap& map, Dart d) const;

  std::vector<glm::vec3> positions_;
  std::vector<std::uint32_t> face_offsets_, corners_;
  std::vector<Dart> face_darts_;
  std::vector<std::uint32_t> corner_slot_;   // per dart: its corner slot when it starts a corner
  std::vector<std::int8_t> sign_;            // per dart (a 3-map's are kept for update())
  std::vector<std::uint8_t> walked_;         // per dart, scratch of the 3-map orientation
  std::vector<std::uint32_t> vertex_stamp_;  // per vertex cell id: the update that patched it
  std::uint32_t stamp_ = 0;
  std::size_t first_appended_ = 0;
  std::vector<Dart> queue_;
  std::size_t capacity_ = 0;
  JournalMark mark_{};
  std::vector<std::uint32_t> updated_slots_;
  bool built_ = false;
};

}  // namespace morphomap
