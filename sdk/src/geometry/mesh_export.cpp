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

}  // namespace

MeshExtraction::MeshExtraction(MeshExportOptions options) : options_(options) {}

void MeshExtraction::rebuild(const GMap& map) {
  if (map.dimension() != 2 && map.dimension() != 3)
    throw MeshExportError("mesh export: a " + std::to_string(map.dimension()) +
                          "-map has no surface to export (2-maps and 3-maps only)");
  geometry_detail::require_positions<MeshExportError>(map, "mesh export");
  select_faces(map);
  orient_faces(map);
  build_tables(map);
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

// The mesh's vertices (the vertex cells met by exported faces, in cell id order), their
// positions, every face's corners and colour: what the writers read.
void MeshExtraction::build_tables(const GMap& map) {
  const auto& position = geometry_detail::require_positions<MeshExportError>(map, "mesh export");
  // one walk around every face (the walks are what costs: a chain of loads each): its corners'
  // vertex cells, renumbered below
  corner_offsets_.assign(1, 0);
  corner_vertices_.clear();
  const std::span<const std::uint32_t> vertex_of_dart = map.cell_id_array(kVertex);
  for (const Dart p : face_darts_) {
    Dart x = p;
    do {
      corner_vertices_.push_back(vertex_of_dart[x]);
      x = map.alpha(1, map.alpha(0, x));
    } while (x != p);
    corner_offsets_.push_back(static_cast<std::uint32_t>(corner_vertices_.size()));
  }
  const std::size_t cells = map.cell_id_capacity(kVertex);
  mesh_vertex_of_cell_.assign(cells, kUnassigned);
  for (const std::uint32_t c : corner_vertices_) mesh_vertex_of_cell_[c] = 0;
  shared_cells_.clear();
  for (std::uint32_t c = 0; c < cells; ++c)
    if (mesh_vertex_of_cell_[c] != kUnassigned) {
      mesh_vertex_of_cell_[c] = static_cast<std::uint32_t>(shared_cells_.size());
      shared_cells_.push_back(c);
    }
  for (std::uint32_t& v : corner_vertices_) v = mesh_vertex_of_cell_[v];
  shared_positions_.resize(shared_cells_.size());
  for (std::size_t i = 0; i < shared_cells_.size(); ++i)
    shared_positions_[i] = exported_direction(position[shared_cells_[i]], options_.up_axis);

  const auto* rgb = geometry_detail::find_typed_column<glm::vec3>(map, kFace, kColorAttribute);
  const auto* rgba = geometry_detail::find_typed_column<glm::vec4>(map, kFace, kColorAttribute);
  colors_ = !options_.colors ? ColorKind::none
            : rgba           ? ColorKind::rgba
            : rgb            ? ColorKind::rgb
                             : ColorKind::none;
  face_colors_.clear();
  if (colors_ != ColorKind::none) {
    face_colors_.resize(face_darts_.size());
    for (std::size_t f = 0; f < face_darts_.size(); ++f) {
      const std::uint32_t c = map.cell_id(kFace, face_darts_[f]);
      face_colors_[f] = rgba ? (*rgba)[c] : glm::vec4((*rgb)[c], 1.0f);
    }
  }
  built_ = true;
  mesh_current_ = false;
}

const SurfaceMesh& MeshExtraction::mesh() const {
  if (!mesh_current_) make_openmesh();
  return mesh_;
}

std::span<const std::uint32_t> MeshExtraction::vertex_cells() const {
  if (!mesh_current_) make_openmesh();
  return vertex_cells_;
}

std::size_t MeshExtraction::duplicated_vertices() const {
  if (!mesh_current_) make_openmesh();
  return duplicated_;
}

// OpenMesh's mesh of the tables: the shared vertices, then one face per exported 2-cell; a face
// OpenMesh refuses to join to its neighbours (a vertex cell met twice, a non-orientable strip, a
// non-manifold edge or vertex) gets copies of its vertices.
void MeshExtraction::make_openmesh() const {
  const auto point = [](const glm::vec3& p) { return SurfaceMesh::Point(p.x, p.y, p.z); };
  mesh_.clean_keep_reservation();
  if (colors_ != ColorKind::none && !mesh_.has_face_colors()) mesh_.request_face_colors();
  if (colors_ == ColorKind::none && mesh_.has_face_colors()) mesh_.release_face_colors();
  mesh_.reserve(shared_cells_.size(), corner_vertices_.size(), face_darts_.size());
  for (const glm::vec3& p : shared_positions_) mesh_.add_vertex(point(p));
  vertex_cells_.assign(shared_cells_.begin(), shared_cells_.end());
  duplicate_sources_.clear();
  duplicated_ = 0;
  QuietOpenMesh quiet;
  for (std::size_t f = 0; f < face_darts_.size(); ++f) {
    corners_.clear();
    bool repeated = false;
    for (const std::uint32_t v : face_corners(f)) {
      const OpenMesh::VertexHandle h(static_cast<int>(v));
      repeated = repeated || std::find(corners_.begin(), corners_.end(), h) != corners_.end();
      corners_.push_back(h);
    }
    OpenMesh::FaceHandle handle;
    if (!repeated) handle = mesh_.add_face(corners_);
    if (!handle.is_valid()) {
      for (auto& h : corners_) {
        const auto source = static_cast<std::uint32_t>(h.idx());
        h = mesh_.add_vertex(point(shared_positions_[source]));
        vertex_cells_.push_back(shared_cells_[source]);
        duplicate_sources_.push_back(source);
      }
      duplicated_ += corners_.size();
      handle = mesh_.add_face(corners_);
      if (!handle.is_valid())
        throw MeshExportError("mesh export: OpenMesh refused face of dart " +
                              std::to_string(face_darts_[f]) + " even with vertices of its own");
    }
    if (colors_ != ColorKind::none) {
      const glm::vec4 c = face_colors_[f];
      mesh_.set_color(handle, SurfaceMesh::Color(c.r, c.g, c.b, c.a));
    }
  }
  mesh_current_ = true;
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
  if (!built_)
    throw MeshExportError("mesh refresh: the extraction was not built (call rebuild first)");
  for (std::size_t i = 0; i < shared_cells_.size(); ++i) {
    const std::uint32_t c = shared_cells_[i];
    if (c >= position.size())
      throw MeshExportError("mesh refresh: vertex cell " + std::to_string(c) +
                            " no longer exists; the topology changed, call rebuild");
    shared_positions_[i] = exported_direction(position[c], options_.up_axis);
  }
  if (!mesh_current_) return;
  const auto point = [](const glm::vec3& p) { return SurfaceMesh::Point(p.x, p.y, p.z); };
  for (std::size_t i = 0; i < shared_positions_.size(); ++i)
    mesh_.point(OpenMesh::VertexHandle(static_cast<int>(i))) = point(shared_positions_[i]);
  for (std::size_t j = 0; j < duplicate_sources_.size(); ++j)
    mesh_.point(OpenMesh::VertexHandle(static_cast<int>(shared_positions_.size() + j))) =
        point(shared_positions_[duplicate_sources_[j]]);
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
