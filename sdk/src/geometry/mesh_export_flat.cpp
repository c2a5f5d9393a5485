#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "column_lookup.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

void FlatMesh::rebuild(const GMap& map) {
  if (map.dimension() != 2 && map.dimension() != 3)
    throw MeshExportError("flat mesh: a " + std::to_string(map.dimension()) +
                          "-map; the flat mesh takes 2-maps and 3-maps");
  geometry_detail::require_positions<MeshExportError>(map, "flat mesh");
  if (map.dimension() == 2)
    orient_and_collect(map);
  else
    collect_boundary(map);
  capacity_ = map.capacity();
  mark_ = map.journal_mark();
  built_ = true;
  updated_slots_.clear();
  first_appended_ = 0;
  refresh_positions(map);
}

void FlatMesh::add_face(const GMap& map, Dart f) {
  face_darts_.push_back(f);
  Dart x = f;
  do {
    corner_slot_[x] = static_cast<std::uint32_t>(corners_.size());
    corners_.push_back(map.cell_id(kVertex, x));
    x = map.alpha(1, map.alpha(0, x));
  } while (x != f);
  face_offsets_.push_back(static_cast<std::uint32_t>(corners_.size()));
}

// Signs alternate along each face and the two faces of an edge get opposite signs at the same
// vertex, so every face walked from a positive dart runs a shared edge opposite to its neighbour:
// a breadth-first walk over alpha_2 from the smallest dart of each component. A non-orientable
// part keeps the first sign it got.
// No face yet, and per dart neither a sign nor a corner slot; returns the map's capacity.
std::size_t FlatMesh::reset_faces(const GMap& map) {
  const std::size_t n = map.capacity();
  sign_.assign(n, 0);
  corner_slot_.assign(n, kNoSlot);
  face_darts_.clear();
  face_offsets_.assign(1, 0);
  corners_.clear();
  return n;
}

void FlatMesh::orient_and_collect(const GMap& map) {
  const std::size_t n = reset_faces(map);
  auto sign_face = [&](Dart d, std::int8_t s) {
    Dart x = d;
    do {
      sign_[x] = s;
      const Dart y = map.alpha(0, x);
      if (y == x) return false;
      sign_[y] = static_cast<std::int8_t>(-s);
      x = map.alpha(1, y);
      if (x == y) return false;
    } while (x != d);
    return true;
  };
  auto mark_open = [&](Dart d) {
    foreach_dart_of_orbit(map, d, alpha_bit(0) | alpha_bit(1), [&](Dart z) { sign_[z] = 1; });
  };
  for (Dart start = 0; start < n; ++start) {
    if (!map.is_alive(start) || sign_[start] != 0) continue;
    if (!sign_face(start, 1)) {
      mark_open(start);
      continue;
    }
    queue_.assign(1, start);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const Dart f = queue_[head];
      add_face(map, sign_[f] > 0 ? f : map.alpha(0, f));
      Dart x = f;
      do {
        for (const Dart y : {x, map.alpha(0, x)}) {
          const Dart e = map.alpha(2, y);
          if (e == y || sign_[e] != 0) continue;
          if (sign_face(e, static_cast<std::int8_t>(-sign_[y])))
            queue_.push_back(e);
          else
            mark_open(e);
        }
        x = map.alpha(1, map.alpha(0, x));
      } while (x != f);
    }
  }
}

// A corner starts at a positive dart c; its partner alpha_0 of the previous corner lies at the
// same vertex and reaches c by alpha_1.
std::uint32_t FlatMesh::slot_of(const GMap& map, Dart d) const {
  const std::uint32_t s = corner_slot_[d];
  return s != kNoSlot ? s : corner_slot_[map.alpha(1, d)];
}

// An unsew keeps every face and its corners and splits vertices only: the first piece of a split
// vertex keeps its id, the other pieces get new ones, and each piece holds an end of a broken
// link. So the corners to look at are those of the vertices of the broken links' ends. An alpha_3
// unsew also makes both sides of the face it opens boundary faces: those are appended. (On a
// 3-map an alpha_2 unsew rebuilds: it could split a volume, whose orientation update() keeps.)
bool FlatMesh::update(const GMap& map) {
  const bool same_map =
      built_ && map.capacity() == capacity_ && map.dimension() >= 2 && map.dimension() <= 3;
  const auto changes = same_map ? map.changes_since(mark_) : std::nullopt;
  const unsigned top = map.dimension();
  const bool only_unsews =
      changes && std::all_of(changes->begin(), changes->end(),
                             [top](const LinkChange& c) { return !c.linked && c.alpha == top; });
  if (!only_unsews) {
    rebuild(map);
    return false;
  }
  updated_slots_.clear();
  first_appended_ = face_count();
  if (top == 3)
    for (const LinkChange& c : *changes)
      if (c.alpha == 3) {
        append_exposed_face(map, c.a);
        append_exposed_face(map, c.b);
      }
  patch_vertices(map, *changes);
  mark_ = map.journal_mark();
  refresh_positions(map);
  return true;
}

// Every corner of the vertices at the broken links' ends gets its vertex's id; each vertex is
// walked once per update (a stamp per vertex cell id).
bool FlatMesh::patch_vertices(const GMap& map, std::span<const LinkChange> changes) {
  vertex_stamp_.resize(map.cell_id_capacity(kVertex), 0);
  if (++stamp_ == 0) {
    std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0);
    stamp_ = 1;
  }
  auto patch_vertex = [&](Dart end) {
    if (!map.is_alive(end)) return;
    const std::uint32_t id = map.cell_id(kVertex, end);
    if (vertex_stamp_[id] == stamp_) return;
    vertex_stamp_[id] = stamp_;
    foreach_dart_of_cell(map, kVertex, end, [&](Dart z) {
      const std::uint32_t s = slot_of(map, z);
      if (s == kNoSlot || corners_[s] == id) return;
      corners_[s] = id;
      updated_slots_.push_back(s);
    });
  };
  for (const LinkChange& c : changes) {
    patch_vertex(c.a);
    patch_vertex(c.b);
  }
  return !updated_slots_.empty();
}

void FlatMesh::refresh_positions(const GMap& map) {
  const auto& source = geometry_detail::require_positions<MeshExportError>(map, "flat mesh");
  const auto& values = source.values();
  positions_.resize(values.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::copy(values.begin() + static_cast<std::ptrdiff_t>(r.begin()),
                                values.begin() + static_cast<std::ptrdiff_t>(r.end()),
                                positions_.begin() + static_cast<std::ptrdiff_t>(r.begin()));
                    });
}

}  // namespace morphomap
