#include "morphomap/geometry/polygon_soup.hpp"

#include <algorithm>
#include <numeric>

#include "face_darts.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {

namespace {

using geometry_detail::describe_point;
using geometry_detail::EdgeSide;
using geometry_detail::face_of_corner;
using geometry_detail::kUnassigned;

constexpr const char* kPolygonIndexNote = " (indices count from 0 in file order)";

[[noreturn]] void refuse(const PolygonSoup& soup, const std::string& what) {
  throw MeshImportError(soup.source + ": " + what);
}

std::string vertex_name(const PolygonSoup& soup, std::uint32_t v) {
  return "vertex " + std::to_string(v) + " " + describe_point(soup.positions[v]);
}

std::string list_faces(std::vector<std::uint32_t> faces) {
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::string out;
  for (std::size_t i = 0; i < faces.size() && i < 8; ++i)
    out += (i ? ", " : "") + std::to_string(faces[i]);
  if (faces.size() > 8) out += ", ...";
  return out;
}

void check_structure(const PolygonSoup& soup) {
  const auto& off = soup.face_offsets;
  if (off.empty() || off.front() != 0 || off.back() != soup.face_vertices.size())
    refuse(soup,
           "malformed polygon soup: face_offsets must start at 0 and end at the number of "
           "face vertices (" +
               std::to_string(soup.face_vertices.size()) + ")");
  if (soup.face_count() == 0) refuse(soup, "the mesh has no face");
  if (!soup.face_colors.empty() && soup.face_colors.size() != soup.face_count())
    refuse(soup, std::to_string(soup.face_colors.size()) + " face colours for " +
                     std::to_string(soup.face_count()) + " faces");
  if (!soup.vertex_colors.empty() && soup.vertex_colors.size() != soup.positions.size())
    refuse(soup, std::to_string(soup.vertex_colors.size()) + " vertex colours for " +
                     std::to_string(soup.positions.size()) + " vertices");
  if (2 * soup.face_vertices.size() >= kNoDart) refuse(soup, "the mesh needs more than 2^32 darts");
}

// Face vertices with welding applied, every face checked against the per-face rules.
std::vector<std::uint32_t> checked_vertices(const PolygonSoup& soup,
                                            const SurfaceBuildOptions& options) {
  const std::size_t nv = soup.positions.size();
  std::vector<std::uint32_t> canonical(nv);
  std::iota(canonical.begin(), canonical.end(), 0u);
  if (options.weld_equal_positions) {
    std::vector<std::uint32_t> order(canonical);
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      const auto &p = soup.positions[a], &q = soup.positions[b];
      if (p.x != q.x) return p.x < q.x;
      if (p.y != q.y) return p.y < q.y;
      if (p.z != q.z) return p.z < q.z;
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 1; i < nv; ++i)
      if (soup.positions[order[i]] == soup.positions[order[i - 1]])
        canonical[order[i]] = canonical[order[i - 1]];
  }
  std::vector<std::uint32_t> out(soup.face_vertices.size());
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    const std::string name = "face " + std::to_string(f);
    if (face.size() < 3)
      refuse(soup, name + " has " + std::to_string(face.size()) +
                       " corners; a polygon needs at least 3" + kPolygonIndexNote);
    const std::size_t first = soup.face_offsets[f];
    for (std::size_t j = 0; j < face.size(); ++j) {
      if (face[j] >= nv)
        refuse(soup, name + " refers to vertex " + std::to_string(face[j]) + " but the mesh has " +
                         std::to_string(nv) + " vertices" + kPolygonIndexNote);
      out[first + j] = canonical[face[j]];
    }
    for (std::size_t j = 0; j < face.size(); ++j)
      for (std::size_t k = j + 1; k < face.size(); ++k)
        if (out[first + j] == out[first + k])
          refuse(soup, name + " visits " + vertex_name(soup, out[first + j]) +
                           " twice; a face must go through distinct vertices" + kPolygonIndexNote);
  }
  return out;
}

// Sews alpha_2 across every edge with two sides; refuses edges with more.
void sew_edges(const PolygonSoup& soup, GMap& map, std::span<const std::uint32_t> vertices,
               std::span<const std::uint32_t> dart_vertex, SurfaceBuildReport& report) {
  const auto& off = soup.face_offsets;
  std::vector<EdgeSide> sides(vertices.size());
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t first = off[f], k = off[f + 1] - first;
    for (std::uint32_t j = 0; j < k; ++j)
      sides[first + j] = {
          geometry_detail::edge_key(vertices[first + j], vertices[first + (j + 1) % k]), first + j};
  }
  std::sort(sides.begin(), sides.end(), [](const EdgeSide& a, const EdgeSide& b) {
    return a.key != b.key ? a.key < b.key : a.corner < b.corner;
  });
  auto a2 = map.alpha_array_for_building(2);
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i == 1) {
      ++report.boundary_edges;
    } else if (j - i == 2) {
      if (geometry_detail::link_sides(a2, dart_vertex, sides[i].corner, sides[i + 1].corner))
        ++report.inconsistent_edges;
    } else {
      std::vector<std::uint32_t> faces;
      for (std::size_t k = i; k < j; ++k) faces.push_back(face_of_corner(off, sides[k].corner));
      const auto a = static_cast<std::uint32_t>(sides[i].key >> 32);
      const auto b = static_cast<std::uint32_t>(sides[i].key & 0xffffffffu);
      refuse(soup, "non-manifold edge between " + vertex_name(soup, a) + " and " +
                       vertex_name(soup, b) + ": shared by " + std::to_string(j - i) + " faces (" +
                       list_faces(faces) + "); a surface edge belongs to at most two faces" +
                       kPolygonIndexNote);
    }
    i = j;
  }
}

[[noreturn]] void refuse_split_vertex(const PolygonSoup& soup, std::uint32_t v,
                                      std::span<const std::uint32_t> dart_vertex,
                                      std::span<const std::uint32_t> cell_of) {
  // group the faces around v by fan
  std::vector<std::uint32_t> fan_ids;
  std::vector<std::vector<std::uint32_t>> fans;
  for (std::size_t d = 0; d < dart_vertex.size(); ++d) {
    if (dart_vertex[d] != v) continue;
    const auto it = std::find(fan_ids.begin(), fan_ids.end(), cell_of[d]);
    const std::size_t k = static_cast<std::size_t>(it - fan_ids.begin());
    if (it == fan_ids.end()) {
      fan_ids.push_back(cell_of[d]);
      fans.emplace_back();
    }
    fans[k].push_back(face_of_corner(soup.face_offsets, static_cast<std::uint32_t>(d / 2)));
  }
  std::string groups;
  for (std::size_t k = 0; k < fans.size() && k < 4; ++k)
    groups += (k ? " | " : "") + list_faces(fans[k]);
  refuse(soup, "non-manifold " + vertex_name(soup, v) + ": its faces form " +
                   std::to_string(fans.size()) + " separate fans (faces " + groups +
                   "); a surface vertex needs a single fan of faces (a disc, or a half-disc on the "
                   "boundary); SurfaceBuildOptions::split_nonmanifold_vertices splits it instead" +
                   kPolygonIndexNote);
}

/// Dart 2c sits at corner c's vertex, dart 2c + 1 at the next corner's (face_darts.hpp): each gets
/// that corner's texture coordinate and normal.
template <class T>
void copy_per_corner(const PolygonSoup& soup, const std::vector<T>& per_corner,
                     std::vector<T>& per_dart) {
  per_dart.resize(2 * per_corner.size());
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t first = soup.face_offsets[f], end = soup.face_offsets[f + 1];
    for (std::uint32_t c = first; c < end; ++c) {
      per_dart[2 * c] = per_corner[c];
      per_dart[2 * c + 1] = per_corner[c + 1 < end ? c + 1 : first];
    }
  }
}

void add_corner_attributes(const PolygonSoup& soup, GMap& map) {
  if (soup.corner_uvs.size() == soup.face_vertices.size() && !soup.corner_uvs.empty())
    copy_per_corner(soup, soup.corner_uvs,
                    map.add_attribute<glm::vec2>(kDartLevel, kUvAttribute).column().values());
  if (soup.corner_normals.size() == soup.face_vertices.size() && !soup.corner_normals.empty())
    copy_per_corner(soup, soup.corner_normals,
                    map.add_attribute<glm::vec3>(kDartLevel, kNormalAttribute).column().values());
}

/// Every dart of face f (darts 2 off[f] .. 2 off[f + 1]) gets the face's material.
void add_face_materials(const PolygonSoup& soup, GMap& map) {
  if (soup.face_materials.size() != soup.face_count()) return;
  std::vector<std::uint32_t> value_of(soup.material_names.size());
  for (std::size_t m = 0; m < value_of.size(); ++m)
    value_of[m] = map.material_value(soup.material_names[m]);
  auto& material =
      map.add_attribute<std::uint32_t>(kDartLevel, kMaterialAttribute).column().values();
  material.resize(map.capacity());
  const auto& off = soup.face_offsets;
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t m = soup.face_materials[f];
    const std::uint32_t value = m < value_of.size() ? value_of[m] : 0;
    std::fill(material.begin() + 2 * off[f], material.begin() + 2 * off[f + 1], value);
  }
}

/// Every vertex cell gets the colour of the soup vertex it came from (its "source_vertex").
void add_vertex_colors(const PolygonSoup& soup, const std::vector<std::uint32_t>& source_vertex,
                       GMap& map) {
  if (soup.vertex_colors.empty()) return;
  auto& colors = map.add_attribute<glm::vec4>(kVertex, kVertexColorAttribute).column().values();
  colors.resize(source_vertex.size());
  for (std::size_t c = 0; c < source_vertex.size(); ++c)
    colors[c] = soup.vertex_colors[source_vertex[c]];
}

}  // namespace

GMap make_surface_from_polygons(const PolygonSoup& soup, const SurfaceBuildOptions& options,
                                SurfaceBuildReport* report_out) {
  check_structure(soup);
  SurfaceBuildReport report;
  const std::vector<std::uint32_t> vertices = checked_vertices(soup, options);
  const auto& off = soup.face_offsets;

  GMap map(2);
  map.append_darts(2 * vertices.size());
  geometry_detail::link_face_cycles(map, off);
  const std::vector<std::uint32_t> dart_vertex = geometry_detail::dart_vertices(off, vertices);
  sew_edges(soup, map, vertices, dart_vertex, report);

  // vertex cells: the orbits <alpha_1, alpha_2>, one per fan
  std::vector<std::uint32_t> cell_of;
  const std::uint32_t cells =
      geometry_detail::number_orbits(map, alpha_bit(1) | alpha_bit(2), cell_of);
  const std::uint32_t split =
      geometry_detail::find_split_vertex(dart_vertex, cell_of, soup.positions.size());
  if (split != kUnassigned && !options.split_nonmanifold_vertices)
    refuse_split_vertex(soup, split, dart_vertex, cell_of);

  std::vector<std::uint32_t> fan_count(soup.positions.size(), 0);
  std::vector<std::uint8_t> cell_seen(cells, 0);
  for (std::size_t d = 0; d < dart_vertex.size(); ++d)
    if (!cell_seen[cell_of[d]]) {
      cell_seen[cell_of[d]] = 1;
      ++fan_count[dart_vertex[d]];
    }
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (fan_count[v] == 0) ++report.unused_vertices;
    if (fan_count[v] > 1) ++report.split_vertices;
  }

  std::vector<glm::vec3> cell_position(cells);
  for (std::size_t d = 0; d < dart_vertex.size(); ++d)
    cell_position[cell_of[d]] = soup.positions[dart_vertex[d]];
  map.cell_ids_for_building(kVertex) = std::move(cell_of);
  map.adopt_cell_ids(kVertex, cells);
  map.add_attribute<glm::vec3>(kVertex, kPositionAttribute).column().values() =
      std::move(cell_position);
  auto& source_vertex =
      map.add_attribute<std::uint32_t>(kVertex, kSourceVertexAttribute).column().values();
  source_vertex.resize(cells);
  for (std::size_t d = 0; d < dart_vertex.size(); ++d)
    source_vertex[map.cell_id(kVertex, static_cast<Dart>(d))] = dart_vertex[d];
  add_vertex_colors(soup, source_vertex, map);
  add_corner_attributes(soup, map);
  add_face_materials(soup, map);

  if (!soup.face_colors.empty()) {
    auto& face_of = map.cell_ids_for_building(kFace);
    for (std::uint32_t f = 0; f < soup.face_count(); ++f)
      std::fill(face_of.begin() + 2 * off[f], face_of.begin() + 2 * off[f + 1], f);
    map.adopt_cell_ids(kFace, soup.face_count());
    const bool alpha = std::any_of(soup.face_colors.begin(), soup.face_colors.end(),
                                   [](const glm::vec4& c) { return c.a != 1.0f; });
    if (alpha) {
      map.add_attribute<glm::vec4>(kFace, kColorAttribute).column().values() = soup.face_colors;
    } else {
      auto& values = map.add_attribute<glm::vec3>(kFace, kColorAttribute).column().values();
      for (std::size_t f = 0; f < soup.face_count(); ++f)
        values[f] = glm::vec3(soup.face_colors[f]);
    }
    report.colors = true;
  }
  if (report_out) *report_out = report;
  return map;
}

}  // namespace morphomap
