#include "morphomap/geometry/mesh_export.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "column_lookup.hpp"
#include "face_darts.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/ply_writer.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/traversal.hpp"
#include "openmesh_io.hpp"

namespace morphomap {

namespace {

using geometry_detail::kUnassigned;
using geometry_detail::QuietOpenMesh;

SurfaceMesh::Point to_point(const glm::vec3& p, UpAxis up) {
  const glm::vec3 q = exported_direction(p, up);
  return SurfaceMesh::Point(q.x, q.y, q.z);
}

}  // namespace

MeshExtraction::MeshExtraction(MeshExportOptions options) : options_(options) {}

void MeshExtraction::rebuild(const GMap& map) {
  if (map.dimension() != 2 && map.dimension() != 3)
    throw MeshExportError("mesh export: a " + std::to_string(map.dimension()) +
                          "-map has no surface to export (2-maps and 3-maps only)");
  geometry_detail::require_positions<MeshExportError>(map, "mesh export");
  select_faces(map);
  orient_faces(map);
  build_mesh(map);
}

// exported_[d] = 1 for the darts of the faces to export: every dart of a 2-map; the alpha_3-free
// darts of a 3-map; or, with all_faces, one side (the <alpha_0, alpha_1> cycle of the smallest
// dart) of each 2-cell.
void MeshExtraction::select_faces(const GMap& map) {
  const std::size_t n = map.capacity();
  exported_.assign(n, 0);
  if (map.dimension() == 2) {
    for (Dart d = 0; d < n; ++d) exported_[d] = map.is_alive(d) ? 1 : 0;
  } else if (!options_.all_faces) {
    for (Dart d = 0; d < n; ++d) exported_[d] = map.is_alive(d) && map.is_free(3, d) ? 1 : 0;
  } else {
    foreach_cell(map, kFace, [&](Dart d) {
      foreach_dart_of_orbit(map, d, alpha_bit(0) | alpha_bit(1), [&](Dart x) { exported_[x] = 1; });
    });
  }
}

// The exported dart at the same vertex of the same edge in the next exported face around the edge.
Dart MeshExtraction::surface_neighbour(const GMap& map, Dart d) const {
  Dart e = map.alpha(2, d);
  if (e == d || map.dimension() == 2) return e;
  if (options_.all_faces) return exported_[e] ? e : map.alpha(3, e);
  // boundary of a 3-map: turn around the edge through the volumes until the boundary again
  for (std::size_t steps = 0; !map.is_free(3, e); ++steps) {
    if (steps > map.capacity()) return d;  // a broken map: do not loop forever
    e = map.alpha(2, map.alpha(3, e));
  }
  return e;
}

// Gives every exported dart a sign so that along each face the signs alternate and the two faces
// of an edge get opposite signs at the same vertex: each face is then walked from a positive dart
// and neighbours run the shared edge in opposite directions (what OpenMesh needs). Faces are
// visited breadth first from the smallest dart; a non-orientable part keeps its first sign.
void MeshExtraction::orient_faces(const GMap& map) {
  const std::size_t n = map.capacity();
  sign_.assign(n, 0);
  face_darts_.clear();
  open_faces_ = 0;
  // signs one face from dart d with sign s; false when the face is not a closed polygon
  auto sign_face = [&](Dart d, std::int8_t s) {
    Dart x = d;
    std::int8_t sx = s;
    bool closed = true;
    do {
      sign_[x] = sx;
      const Dart y = map.alpha(0, x);
      if (y == x) {
        closed = false;
        break;
      }
      sign_[y] = static_cast<std::int8_t>(-sx);
      x = map.alpha(1, y);
      if (x == y) {
        closed = false;
        break;
      }
    } while (x != d);
    return closed;
  };
  for (Dart start = 0; start < n; ++start) {
    if (!exported_[start] || sign_[start] != 0) continue;
    queue_.clear();
    queue_.push_back(start);
    if (!sign_face(start, 1)) {
      // mark the whole open face as handled so it is not revisited
      foreach_dart_of_orbit(map, start, alpha_bit(0) | alpha_bit(1), [&](Dart x) { sign_[x] = 1; });
      ++open_faces_;
      continue;
    }
    const std::size_t first_face = face_darts_.size();
    bool open = false;  // the piece has a border: its orientation is the walk's, kept as it is
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const Dart f = queue_[head];
      face_darts_.push_back(sign_[f] > 0 ? f : map.alpha(0, f));
      Dart x = f;
      do {
        for (const Dart y : {x, map.alpha(0, x)}) {
          const Dart e = surface_neighbour(map, y);
          open = open || e == y || !exported_[e];
          if (e == y || !exported_[e] || sign_[e] != 0) continue;
          if (sign_face(e, static_cast<std::int8_t>(-sign_[y]))) {
            queue_.push_back(e);
          } else {
            foreach_dart_of_orbit(map, e, alpha_bit(0) | alpha_bit(1),
                                  [&](Dart z) { sign_[z] = 1; });
            ++open_faces_;
          }
        }
        x = map.alpha(1, map.alpha(0, x));
      } while (x != f);
    }
    if (!open) face_outward(map, first_face);
  }
}

// A closed piece (a torus, the boundary of a volume) is walked from an arbitrary first sign, so
// half of them would come out inside out: a viewer would show their back faces. The sign of
// the enclosed volume (the divergence theorem over the faces) tells, and the piece is turned
// when it is negative. Open pieces (a cloth) keep the walk's orientation.
void MeshExtraction::face_outward(const GMap& map, std::size_t first_face) {
  const auto& position = geometry_detail::require_positions<MeshExportError>(map, "mesh export");
  double volume = 0.0;
  for (std::size_t k = first_face; k < face_darts_.size(); ++k) {
    const Dart p = face_darts_[k];
    const glm::dvec3 origin(position[map.cell_id(kVertex, p)]);
    Dart x = map.alpha(1, map.alpha(0, p));
    glm::dvec3 previous(position[map.cell_id(kVertex, x)]);
    for (x = map.alpha(1, map.alpha(0, x)); x != p; x = map.alpha(1, map.alpha(0, x))) {
      const glm::dvec3 next(position[map.cell_id(kVertex, x)]);
      volume += glm::dot(origin, glm::cross(previous, next));
      previous = next;
    }
  }
  if (volume < 0.0)
    for (std::size_t k = first_face; k < face_darts_.size(); ++k)
      face_darts_[k] = map.alpha(0, face_darts_[k]);
}

void MeshExtraction::build_mesh(const GMap& map) {
  const auto& position = geometry_detail::require_positions<MeshExportError>(map, "mesh export");
  const std::size_t cells = map.cell_id_capacity(kVertex);

  // mesh vertices: the vertex cells met by exported faces, in cell id order
  mesh_vertex_of_cell_.assign(cells, kUnassigned);
  for (const Dart p : face_darts_) {
    Dart x = p;
    do {
      mesh_vertex_of_cell_[map.cell_id(kVertex, x)] = 0;
      x = map.alpha(1, map.alpha(0, x));
    } while (x != p);
  }
  vertex_cells_.clear();
  for (std::uint32_t c = 0; c < cells; ++c)
    if (mesh_vertex_of_cell_[c] != kUnassigned) {
      mesh_vertex_of_cell_[c] = static_cast<std::uint32_t>(vertex_cells_.size());
      vertex_cells_.push_back(c);
    }

  const auto* rgb = geometry_detail::find_typed_column<glm::vec3>(map, kFace, kColorAttribute);
  const auto* rgba = geometry_detail::find_typed_column<glm::vec4>(map, kFace, kColorAttribute);
  colors_ = !options_.colors ? ColorKind::none
            : rgba           ? ColorKind::rgba
            : rgb            ? ColorKind::rgb
                             : ColorKind::none;

  mesh_.clean_keep_reservation();
  if (colors_ != ColorKind::none && !mesh_.has_face_colors()) mesh_.request_face_colors();
  if (colors_ == ColorKind::none && mesh_.has_face_colors()) mesh_.release_face_colors();
  for (const std::uint32_t c : vertex_cells_)
    mesh_.add_vertex(to_point(position[c], options_.up_axis));

  QuietOpenMesh quiet;
  duplicated_ = 0;
  corner_offsets_.assign(1, 0);
  corner_vertices_.clear();
  for (const Dart p : face_darts_) {
    corners_.clear();
    bool repeated = false;
    Dart x = p;
    do {
      const OpenMesh::VertexHandle v(
          static_cast<int>(mesh_vertex_of_cell_[map.cell_id(kVertex, x)]));
      repeated = repeated || std::find(corners_.begin(), corners_.end(), v) != corners_.end();
      corners_.push_back(v);
      x = map.alpha(1, map.alpha(0, x));
    } while (x != p);
    // the files name the cell's shared vertex even where OpenMesh needs a copy below
    for (const auto v : corners_) corner_vertices_.push_back(static_cast<std::uint32_t>(v.idx()));
    OpenMesh::FaceHandle f;
    if (!repeated) f = mesh_.add_face(corners_);
    if (!f.is_valid()) {
      // OpenMesh refused the shared vertices: give this face copies of its own
      x = p;
      for (auto& v : corners_) {
        const std::uint32_t cell = map.cell_id(kVertex, x);
        v = mesh_.add_vertex(to_point(position[cell], options_.up_axis));
        vertex_cells_.push_back(cell);
        x = map.alpha(1, map.alpha(0, x));
      }
      duplicated_ += corners_.size();
      f = mesh_.add_face(corners_);
      if (!f.is_valid())
        throw MeshExportError("mesh export: OpenMesh refused face of dart " + std::to_string(p) +
                              " even with vertices of its own");
    }
    corner_offsets_.push_back(static_cast<std::uint32_t>(corner_vertices_.size()));
    if (colors_ == ColorKind::rgba) {
      const glm::vec4 c = (*rgba)[map.cell_id(kFace, p)];
      mesh_.set_color(f, SurfaceMesh::Color(c.r, c.g, c.b, c.a));
    } else if (colors_ == ColorKind::rgb) {
      const glm::vec3 c = (*rgb)[map.cell_id(kFace, p)];
      mesh_.set_color(f, SurfaceMesh::Color(c.r, c.g, c.b, 1.0f));
    }
  }
}

void MeshExtraction::corner_darts(const GMap& map, std::vector<Dart>& out) const {
  out.resize(corner_count());
  for (std::size_t f = 0; f < face_darts_.size(); ++f) {
    Dart x = face_darts_[f];
    for (std::size_t c = corner_offsets_[f]; c < corner_offsets_[f + 1]; ++c) {
      out[c] = x;
      x = map.alpha(1, map.alpha(0, x));
    }
  }
}

void MeshExtraction::refresh_positions(const GMap& map) {
  const auto& position = geometry_detail::require_positions<MeshExportError>(map, "mesh refresh");
  if (mesh_.n_vertices() != vertex_cells_.size())
    throw MeshExportError("mesh refresh: the extraction was not built (call rebuild first)");
  for (std::size_t i = 0; i < vertex_cells_.size(); ++i) {
    const std::uint32_t c = vertex_cells_[i];
    if (c >= position.size())
      throw MeshExportError("mesh refresh: vertex cell " + std::to_string(c) +
                            " no longer exists; the topology changed, call rebuild");
    mesh_.point(OpenMesh::VertexHandle(static_cast<int>(i))) =
        to_point(position[c], options_.up_axis);
  }
}

void write_mesh_file(const MeshExtraction& extraction, const std::filesystem::path& file,
                     const GMap* map) {
  const std::string name = file.string();
  if (file.extension() == ".obj") {
    ObjText text;
    write_obj_file(extraction, map, file, text);
    return;
  }
  if (file.extension() == ".ply") {
    PlyWriter writer;
    write_ply_file(extraction, map, file, writer);
    return;
  }
  OpenMesh::IO::Options options;
  if (extraction.has_colors()) {
    options += OpenMesh::IO::Options::FaceColor;
    if (extraction.colors_have_alpha()) options += OpenMesh::IO::Options::ColorAlpha;
  }
  if (!geometry_detail::openmesh_writes(file))
    throw MeshExportError(name + ": OpenMesh has no writer for the extension '" +
                          file.extension().string() + "' (use .obj, .off, .ply or .stl)");
  QuietOpenMesh quiet;
  // 9 significant digits give every float back exactly
  if (!OpenMesh::IO::write_mesh(extraction.mesh(), name, options, 9)) {
    std::error_code ec;
    std::filesystem::remove(file, ec);  // no half-written file left behind
    throw MeshExportError(name + ": OpenMesh could not write the mesh");
  }
}

void export_surface_mesh(const GMap& map, const std::filesystem::path& file,
                         const MeshExportOptions& options) {
  MeshExtraction extraction(options);
  extraction.rebuild(map);
  write_mesh_file(extraction, file, &map);
}

}  // namespace morphomap
