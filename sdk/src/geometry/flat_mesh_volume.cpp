// FlatMesh for 3-maps: the boundary faces, each facing away from its volume
// (docs/design/0036-flat-mesh-for-volumes.md).
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "column_lookup.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"

namespace morphomap {

namespace {

/// The face side of d closes a polygon (neither alpha_0 nor alpha_1 free along it).
bool face_side_closes(const GMap& map, Dart d) {
  Dart x = d;
  do {
    const Dart y = map.alpha(0, x);
    if (y == x) return false;
    x = map.alpha(1, y);
    if (x == y) return false;
  } while (x != d);
  return true;
}

}  // namespace

// Each boundary face faces away from the volume (3-cell) it bounds, so the orientation is a
// volume's own: a breadth-first walk over alpha_0, alpha_1, alpha_2 from one of its darts gives
// its darts alternating signs (a non-orientable volume keeps the first sign a dart got), and the
// volume its faces enclose, walked from the positive darts (the divergence theorem over triangle
// fans), is positive when the positive darts face out; otherwise the volume's signs are turned.
// Only volumes with a boundary face are oriented, each once: an alpha_3 unsew changes no volume's
// darts, so the signs stay valid for the faces a crack exposes later, and update() orients only
// the volumes it meets for the first time. Neighbours across an edge then run it in opposite
// directions wherever their volumes are not inverted.
void FlatMesh::orient_volume(const GMap& map, Dart d) {
  sign_[d] = 1;
  queue_.assign(1, d);
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const Dart x = queue_[head];
    for (unsigned i = 0; i <= 2; ++i) {
      const Dart e = map.alpha(i, x);
      if (sign_[e] != 0) continue;
      sign_[e] = static_cast<std::int8_t>(-sign_[x]);
      queue_.push_back(e);
    }
  }
  const auto& position = geometry_detail::require_positions<MeshExportError>(map, "flat mesh");
  auto at = [&](Dart x) { return glm::dvec3(position[map.cell_id(kVertex, x)]); };
  constexpr std::int8_t kWalked = 2;  // a positive dart whose face is summed already
  double volume = 0.0;
  for (const Dart p : queue_) {
    if (sign_[p] != 1 || !face_side_closes(map, p)) continue;
    const glm::dvec3 origin = at(p);
    Dart x = map.alpha(1, map.alpha(0, p));
    glm::dvec3 previous = at(x);
    sign_[p] = sign_[x] = kWalked;
    for (x = map.alpha(1, map.alpha(0, x)); x != p; x = map.alpha(1, map.alpha(0, x))) {
      const glm::dvec3 next = at(x);
      volume += glm::dot(origin, glm::cross(previous, next));
      previous = next;
      sign_[x] = kWalked;
    }
  }
  const std::int8_t positive = volume < 0.0 ? -1 : 1;
  for (const Dart x : queue_)
    sign_[x] = static_cast<std::int8_t>(sign_[x] > 0 ? positive : -positive);
}

// One polygon per boundary face side, from its smallest positive dart, in dart order.
void FlatMesh::collect_boundary(const GMap& map) {
  const std::size_t n = reset_faces(map);
  for (Dart d = 0; d < n; ++d) {
    if (!map.is_alive(d) || !map.is_free(3, d)) continue;
    if (sign_[d] == 0) orient_volume(map, d);
    if (sign_[d] > 0 && slot_of(map, d) == kNoSlot && face_side_closes(map, d)) add_face(map, d);
  }
}

// The face side of d, when an alpha_3 unsew has just made it a boundary face and it is not one
// of the faces yet.
bool FlatMesh::append_exposed_face(const GMap& map, Dart d) {
  if (!map.is_alive(d) || !map.is_free(3, d)) return false;
  if (sign_[d] == 0) orient_volume(map, d);
  const Dart p = sign_[d] > 0 ? d : map.alpha(0, d);
  if (sign_[p] <= 0 || slot_of(map, p) != kNoSlot || !face_side_closes(map, p)) return false;
  add_face(map, p);
  return true;
}

}  // namespace morphomap
