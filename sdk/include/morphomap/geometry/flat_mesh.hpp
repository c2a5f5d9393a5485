#pragma once
// The per-frame geometry a viewer or an exporter uploads: flat arrays, positions every frame,
// connectivity rebuilt only where the topology changed.
//
// A 2-map's faces, each a polygon of vertex cell ids, consistently oriented where the surface
// allows it; mesh vertex i is vertex cell i (an id no live dart carries is a vertex no face uses),
// so a seam that an unsew opened shows as separate vertices and no index remapping is needed.
// MeshExtraction (mesh_export.hpp) builds an OpenMesh mesh for files; this is the flat, per-frame
// counterpart: after a batch of unsews, update() rewrites only the corners the unsews moved to a
// new vertex (it reads them off the map's change journal); copying positions is data-parallel.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class FlatMesh {
 public:
  /// Faces, corners and positions from a 2-map with the vertex "position" attribute; throws
  /// MeshExportError (mesh_export.hpp) otherwise. Faces whose darts do not close are left out.
  void rebuild(const GMap& map);
  /// After alpha_2 unsews only (the change journal says which links broke since the last
  /// rebuild or update): the corners around the unlinked darts get their vertices' new ids, then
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

 private:
  void orient_and_collect(const GMap& map);
  std::uint32_t slot_of(const GMap& map, Dart d) const;

  std::vector<glm::vec3> positions_;
  std::vector<std::uint32_t> face_offsets_, corners_;
  std::vector<Dart> face_darts_;
  std::vector<std::uint32_t> corner_slot_;  // per dart: its corner slot when it starts a corner
  std::vector<std::int8_t> sign_;           // per dart, while orienting
  std::vector<Dart> queue_;
  std::size_t capacity_ = 0;
  JournalMark mark_{};
  std::vector<std::uint32_t> updated_slots_;
  bool built_ = false;
};

}  // namespace morphomap
