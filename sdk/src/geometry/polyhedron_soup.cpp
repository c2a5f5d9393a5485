#include "morphomap/geometry/polyhedron_soup.hpp"

#include <algorithm>
#include <numeric>

#include "face_darts.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace morphomap {

void PolyhedronSoup::add_hexahedron(const std::array<std::uint32_t, 8>& v) {
  // the faces of make_hex_grid's template: -x, +x, -y, +y, -z, +z
  add_face({v[0], v[4], v[6], v[2]});
  add_face({v[1], v[3], v[7], v[5]});
  add_face({v[0], v[1], v[5], v[4]});
  add_face({v[2], v[6], v[7], v[3]});
  add_face({v[0], v[2], v[3], v[1]});
  add_face({v[4], v[5], v[7], v[6]});
  end_cell();
}

void PolyhedronSoup::add_prism(const std::array<std::uint32_t, 6>& v) {
  add_face({v[0], v[2], v[1]});
  add_face({v[3], v[4], v[5]});
  add_face({v[0], v[1], v[4], v[3]});
  add_face({v[1], v[2], v[5], v[4]});
  add_face({v[2], v[0], v[3], v[5]});
  end_cell();
}

void PolyhedronSoup::add_tetrahedron(const std::array<std::uint32_t, 4>& v) {
  add_face({v[0], v[2], v[1]});
  add_face({v[0], v[1], v[3]});
  add_face({v[1], v[2], v[3]});
  add_face({v[2], v[0], v[3]});
  end_cell();
}

namespace {

using geometry_detail::describe_point;
using geometry_detail::edge_key;
using geometry_detail::EdgeSide;
using geometry_detail::face_of_corner;
using geometry_detail::kUnassigned;

constexpr const char* kPolyhedronIndexNote = " (indices count from 0)";

[[noreturn]] void refuse(const PolyhedronSoup& soup, const std::string& what) {
  throw MeshImportError(soup.source + ": " + what + kPolyhedronIndexNote);
}

std::string vertex_name(const PolyhedronSoup& soup, std::uint32_t v) {
  return "vertex " + std::to_string(v) + " " + describe_point(soup.positions[v]);
}

std::uint32_t cell_of_face(const PolyhedronSoup& soup, std::uint32_t face) {
  return face_of_corner(soup.cell_offsets, face);  // the same search over the cell offsets
}

void check_structure(const PolyhedronSoup& soup) {
  const auto& off = soup.face_offsets;
  const auto& cells = soup.cell_offsets;
  if (off.empty() || off.front() != 0 || off.back() != soup.face_vertices.size() || cells.empty() ||
      cells.front() != 0 || cells.back() != soup.face_count())
    refuse(soup, "malformed polyhedron soup: offsets must start at 0 and end at the totals");
  if (soup.cell_count() == 0) refuse(soup, "the mesh has no polyhedron");
  if (2 * soup.face_vertices.size() >= kNoDart) refuse(soup, "the mesh needs more than 2^32 darts");
  for (std::uint32_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t first = off[f], k = off[f + 1] - first;
    const std::string name =
        "face " + std::to_string(f) + " of polyhedron " + std::to_string(cell_of_face(soup, f));
    if (k < 3)
      refuse(soup, name + " has " + std::to_string(k) + " corners; a polygon needs at least 3");
    for (std::uint32_t j = 0; j < k; ++j) {
      const std::uint32_t v = soup.face_vertices[first + j];
      if (v >= soup.positions.size())
        refuse(soup, name + " refers to vertex " + std::to_string(v) + " but there are " +
                         std::to_string(soup.positions.size()) + " vertices");
      for (std::uint32_t i = 0; i < j; ++i)
        if (soup.face_vertices[first + i] == v)
          refuse(soup, name + " visits " + vertex_name(soup, v) + " twice");
    }
  }
}

// alpha_2: inside each polyhedron, every edge on exactly two of its faces.
void sew_polyhedra(const PolyhedronSoup& soup, std::span<Dart> a2,
                   std::span<const std::uint32_t> dart_vertex) {
  const auto& off = soup.face_offsets;
  std::vector<EdgeSide> sides;
  for (std::uint32_t c = 0; c < soup.cell_count(); ++c) {
    sides.clear();
    for (std::uint32_t f = soup.cell_offsets[c]; f < soup.cell_offsets[c + 1]; ++f) {
      const std::uint32_t first = off[f], k = off[f + 1] - first;
      for (std::uint32_t j = 0; j < k; ++j)
        sides.push_back(
            {edge_key(soup.face_vertices[first + j], soup.face_vertices[first + (j + 1) % k]),
             first + j});
    }
    std::sort(sides.begin(), sides.end(), [](const EdgeSide& a, const EdgeSide& b) {
      return a.key != b.key ? a.key < b.key : a.corner < b.corner;
    });
    for (std::size_t i = 0; i < sides.size();) {
      std::size_t j = i + 1;
      while (j < sides.size() && sides[j].key == sides[i].key) ++j;
      if (j - i != 2) {
        const auto a = static_cast<std::uint32_t>(sides[i].key >> 32);
        const auto b = static_cast<std::uint32_t>(sides[i].key & 0xffffffffu);
        refuse(soup, "polyhedron " + std::to_string(c) + " is not closed: its edge between " +
                         vertex_name(soup, a) + " and " + vertex_name(soup, b) + " lies on " +
                         std::to_string(j - i) + " of its faces (face " +
                         std::to_string(face_of_corner(off, sides[i].corner)) +
                         (j - i > 1 ? ", ..." : "") +
                         "); every edge of a polyhedron is on exactly two of its faces");
      }
      geometry_detail::link_sides(a2, dart_vertex, sides[i].corner, sides[i + 1].corner);
      i = j;
    }
  }
}

// alpha_3: faces of two polyhedra over the same vertices, matched edge by edge.
void sew_shared_faces(const PolyhedronSoup& soup, std::span<Dart> a3,
                      std::span<const std::uint32_t> dart_vertex) {
  const auto& off = soup.face_offsets;
  const auto& fv = soup.face_vertices;
  std::vector<std::uint32_t> sorted(fv);
  for (std::size_t f = 0; f < soup.face_count(); ++f)
    std::sort(sorted.begin() + off[f], sorted.begin() + off[f + 1]);
  auto key = [&](std::uint32_t f) {
    return std::span<const std::uint32_t>(sorted).subspan(off[f], off[f + 1] - off[f]);
  };
  std::vector<std::uint32_t> order(soup.face_count());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    if (ka.size() != kb.size()) return ka.size() < kb.size();
    if (!std::equal(ka.begin(), ka.end(), kb.begin(), kb.end()))
      return std::lexicographical_compare(ka.begin(), ka.end(), kb.begin(), kb.end());
    return a < b;
  });
  auto same = [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return std::equal(ka.begin(), ka.end(), kb.begin(), kb.end());
  };
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && same(order[i], order[j])) ++j;
    const std::uint32_t f = order[i];
    const std::string face_name =
        "face " + std::to_string(f) + " of polyhedron " + std::to_string(cell_of_face(soup, f));
    if (j - i > 2)
      refuse(soup, face_name + " is shared by " + std::to_string(j - i) +
                       " polyhedra; a face of a volume mesh bounds at most two");
    if (j - i == 2) {
      const std::uint32_t g = order[i + 1];
      if (cell_of_face(soup, f) == cell_of_face(soup, g))
        refuse(soup, "polyhedron " + std::to_string(cell_of_face(soup, f)) + " has two faces (" +
                         std::to_string(f) + " and " + std::to_string(g) +
                         ") on the same vertices");
      const std::uint32_t fo = off[f], go = off[g], k = off[f + 1] - fo;
      for (std::uint32_t a = 0; a < k; ++a) {
        const std::uint64_t e = edge_key(fv[fo + a], fv[fo + (a + 1) % k]);
        std::uint32_t m = 0;
        while (m < k && edge_key(fv[go + m], fv[go + (m + 1) % k]) != e) ++m;
        if (m == k)
          refuse(soup, face_name + " and face " + std::to_string(g) + " of polyhedron " +
                           std::to_string(cell_of_face(soup, g)) +
                           " have the same vertices but are different polygons");
        geometry_detail::link_sides(a3, dart_vertex, fo + a, go + m);
      }
    }
    i = j;
  }
}

}  // namespace

GMap make_volume_from_polyhedra(const PolyhedronSoup& soup, const VolumeBuildOptions& options) {
  check_structure(soup);
  GMap map(3);
  map.append_darts(2 * soup.face_vertices.size());
  geometry_detail::link_face_cycles(map, soup.face_offsets);
  const auto dart_vertex = geometry_detail::dart_vertices(soup.face_offsets, soup.face_vertices);
  sew_polyhedra(soup, map.alpha_array_for_building(2), dart_vertex);
  sew_shared_faces(soup, map.alpha_array_for_building(3), dart_vertex);

  std::vector<std::uint32_t> cell_of;
  const std::uint32_t cells =
      geometry_detail::number_orbits(map, alpha_bit(1) | alpha_bit(2) | alpha_bit(3), cell_of);
  const std::uint32_t split =
      geometry_detail::find_split_vertex(dart_vertex, cell_of, soup.positions.size());
  if (split != kUnassigned && !options.split_nonmanifold_vertices) {
    std::vector<std::uint32_t> groups;
    for (std::size_t d = 0; d < dart_vertex.size(); ++d)
      if (dart_vertex[d] == split &&
          std::find(groups.begin(), groups.end(), cell_of[d]) == groups.end())
        groups.push_back(cell_of[d]);
    refuse(
        soup,
        "non-manifold " + vertex_name(soup, split) + ": the polyhedra around it form " +
            std::to_string(groups.size()) +
            " groups that share no face; VolumeBuildOptions::split_nonmanifold_vertices splits it");
  }
  std::vector<glm::vec3> cell_position(cells);
  for (std::size_t d = 0; d < dart_vertex.size(); ++d)
    cell_position[cell_of[d]] = soup.positions[dart_vertex[d]];
  map.cell_ids_for_building(kVertex) = std::move(cell_of);
  map.adopt_cell_ids(kVertex, cells);
  map.add_attribute<glm::vec3>(kVertex, kPositionAttribute).column().values() =
      std::move(cell_position);
  return map;
}

}  // namespace morphomap
