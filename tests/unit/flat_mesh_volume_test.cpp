// FlatMesh on 3-maps: the boundary faces of a block of hexahedra against an independent count and
// against MeshExtraction's faces, oriented away from the hexahedron each face bounds, and the local
// update after random alpha_3 unsews against a rebuild from scratch.
#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "flat_mesh_test_support.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using Polygon = std::vector<std::uint32_t>;

/// A face's vertex cycle turned to start at its smallest id: equal for equal oriented polygons.
Polygon canonical_cycle(Polygon p) {
  std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
  return p;
}

std::multiset<Polygon> oriented_faces(const FlatMesh& mesh) {
  std::multiset<Polygon> faces;
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    faces.insert(canonical_cycle(Polygon(mesh.corners().begin() + mesh.face_offsets()[f],
                                         mesh.corners().begin() + mesh.face_offsets()[f + 1])));
  return faces;
}

/// Unoriented vertex sets, each sorted: what MeshExtraction's faces are compared by (it orients
/// each closed piece on its own, a crack's pillow included, so only the sets are its to tell).
std::multiset<Polygon> vertex_sets(std::multiset<Polygon> oriented) {
  std::multiset<Polygon> sets;
  for (Polygon p : oriented) {
    std::sort(p.begin(), p.end());
    sets.insert(p);
  }
  return sets;
}

std::multiset<Polygon> extraction_vertex_sets(const GMap& map, std::size_t* faces,
                                              std::size_t* corners, std::size_t* vertices) {
  MeshExtraction extraction;
  extraction.rebuild(map);
  std::multiset<Polygon> sets;
  std::set<std::uint32_t> cells;
  for (std::size_t f = 0; f < extraction.face_darts().size(); ++f) {
    Polygon p;
    for (const std::uint32_t v : extraction.face_corners(f)) {
      p.push_back(extraction.vertex_cells()[v]);
      cells.insert(p.back());
    }
    std::sort(p.begin(), p.end());
    sets.insert(p);
  }
  *faces = extraction.face_darts().size();
  *corners = extraction.corner_count();
  *vertices = cells.size();
  return sets;
}

/// Every face's normal (Newell's) points away from the centre of the hexahedron it bounds: the
/// outside of the solid, or into the crack for a face an unsew exposed.
void expect_faces_point_away_from_their_hexahedra(const GMap& map, const FlatMesh& mesh) {
  const auto positions = mesh.positions();
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    glm::vec3 normal(0.0f), centre(0.0f);
    const std::uint32_t a = mesh.face_offsets()[f], b = mesh.face_offsets()[f + 1];
    for (std::uint32_t k = a; k < b; ++k) {
      const glm::vec3 p = positions[mesh.corners()[k]];
      const glm::vec3 q = positions[mesh.corners()[k + 1 < b ? k + 1 : a]];
      normal += glm::vec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                          (p.x - q.x) * (p.y + q.y));
      centre += p;
    }
    centre /= static_cast<float>(b - a);
    glm::vec3 volume_centre(0.0f);
    float darts = 0.0f;
    foreach_dart_of_cell(map, 3, mesh.face_darts()[f], [&](Dart x) {
      volume_centre += positions[map.cell_id(kVertex, x)];
      darts += 1.0f;
    });
    volume_centre /= darts;
    ASSERT_GT(glm::dot(normal, centre - volume_centre), 0.0f) << "face " << f;
  }
}

void expect_corners_are_the_corner_darts_vertices(const GMap& map, const FlatMesh& mesh) {
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    Dart x = mesh.face_darts()[f];
    ASSERT_TRUE(map.is_free(3, x));
    for (std::uint32_t k = mesh.face_offsets()[f]; k < mesh.face_offsets()[f + 1]; ++k) {
      ASSERT_EQ(mesh.corners()[k], map.cell_id(kVertex, x));
      x = map.alpha(1, map.alpha(0, x));
    }
  }
}

void expect_the_faces_of_the_extraction(const GMap& map, const FlatMesh& mesh) {
  std::size_t faces = 0, corners = 0, vertices = 0;
  const auto theirs = extraction_vertex_sets(map, &faces, &corners, &vertices);
  EXPECT_EQ(mesh.face_count(), faces);
  EXPECT_EQ(mesh.corners().size(), corners);
  EXPECT_EQ(std::set<std::uint32_t>(mesh.corners().begin(), mesh.corners().end()).size(), vertices);
  EXPECT_TRUE(vertex_sets(oriented_faces(mesh)) == theirs);
}

TEST(FlatMeshVolumes, ABlockShowsItsSixSidesFacingOutOnItsSurfaceVertices) {
  const GMap map = make_hex_grid(4, 3, 2);
  FlatMesh mesh;
  mesh.rebuild(map);
  // counted by hand: 2 (4*3 + 3*2 + 4*2) quads, on the 5*4*3 grid points less the 3*2*1 inside
  EXPECT_EQ(mesh.face_count(), 52u);
  EXPECT_EQ(mesh.corners().size(), 4u * 52u);
  EXPECT_EQ(std::set<std::uint32_t>(mesh.corners().begin(), mesh.corners().end()).size(), 54u);
  EXPECT_EQ(mesh.positions().size(), 60u) << "mesh vertex i is vertex cell i, interior ones too";
  // every directed edge (u, v) appears once: a consistently oriented surface
  const auto directed = test::directed_edges(mesh);
  EXPECT_EQ(std::adjacent_find(directed.begin(), directed.end()), directed.end());
  EXPECT_EQ(directed.size(), 4u * 52u);
  expect_faces_point_away_from_their_hexahedra(map, mesh);
  expect_corners_are_the_corner_darts_vertices(map, mesh);
  expect_the_faces_of_the_extraction(map, mesh);
}

TEST(FlatMeshVolumes, ABlockMirroredInsideOutStillFacesOut) {
  HexGridOptions options;
  options.width = 3;
  options.height = 2;
  options.depth = 2;
  options.cell_size = glm::vec3(1.0f, -1.0f, 1.0f);  // a reflection: the darts' classes swap roles
  const GMap map = make_hex_grid(options);
  FlatMesh mesh;
  mesh.rebuild(map);
  EXPECT_EQ(mesh.face_count(), 2u * (6u + 4u + 6u));
  expect_faces_point_away_from_their_hexahedra(map, mesh);
}

TEST(FlatMeshVolumes, LocalUpdateAfterRandomAlpha3UnsewsEqualsARebuild) {
  GMap map = make_hex_grid(5, 4, 3);
  FlatMesh updated;
  updated.rebuild(map);
  std::mt19937 rng(26);
  std::size_t appended_total = 0;
  for (int batch = 0; batch < 6; ++batch) {
    std::vector<Dart> inner;
    for (Dart d = 0; d < map.capacity(); ++d)
      if (map.is_alive(d) && !map.is_free(3, d)) inner.push_back(d);
    ASSERT_FALSE(inner.empty());
    std::shuffle(inner.begin(), inner.end(), rng);
    const std::size_t faces_before = updated.face_count();
    int unsewn = 0;
    for (const Dart d : inner) {
      if (unsewn == 1 + 3 * batch) break;
      if (map.is_free(3, d)) continue;  // its face went with an earlier unsew of this batch
      map.unsew(3, d);
      ++unsewn;
    }
    ASSERT_TRUE(updated.update(map)) << "alpha_3 unsews only: patched, not rebuilt";
    EXPECT_EQ(updated.first_appended_face(), faces_before);
    EXPECT_EQ(updated.face_count(), faces_before + 2u * static_cast<std::size_t>(unsewn))
        << "both sides of every face opened";
    appended_total += updated.face_count() - faces_before;
    FlatMesh fresh;
    fresh.rebuild(map);
    EXPECT_TRUE(oriented_faces(updated) == oriented_faces(fresh)) << "batch " << batch;
    EXPECT_TRUE(std::equal(updated.positions().begin(), updated.positions().end(),
                           fresh.positions().begin(), fresh.positions().end()));
    expect_corners_are_the_corner_darts_vertices(map, updated);
    expect_faces_point_away_from_their_hexahedra(map, updated);
    expect_the_faces_of_the_extraction(map, updated);
  }
  EXPECT_EQ(appended_total, 2u * (1 + 4 + 7 + 10 + 13 + 16));
}

// A cut through the whole block splits vertices on its outside: the corners of the faces that
// were there before must move to the new vertices, and the two halves are two pieces.
TEST(FlatMeshVolumes, ACutThroughTheBlockRewritesTheCornersOfTheSplitVertices) {
  GMap map = make_hex_grid(4, 2, 2);
  FlatMesh updated;
  updated.rebuild(map);
  const auto position = map.attribute<glm::vec3>(kVertex, "position");
  // every face in the plane x = 2
  std::vector<Dart> cut;
  foreach_cell(map, kFace, [&](Dart d) {
    if (map.is_free(3, d)) return;
    bool in_plane = true;
    foreach_dart_of_orbit(map, d, alpha_bit(0) | alpha_bit(1),
                          [&](Dart x) { in_plane = in_plane && position[x].x == 2.0f; });
    if (in_plane) cut.push_back(d);
  });
  ASSERT_EQ(cut.size(), 4u);
  for (const Dart d : cut) map.unsew(3, d);
  ASSERT_TRUE(updated.update(map));
  // each of the 8 vertices on the cut's rim has 4 outside corners, 2 on either side; one side
  // keeps the vertex id, the other's 2 corners get the new one (the middle vertex had none)
  EXPECT_EQ(updated.updated_corners().size(), 8u * 2u);
  FlatMesh fresh;
  fresh.rebuild(map);
  EXPECT_TRUE(oriented_faces(updated) == oriented_faces(fresh));
  EXPECT_EQ(updated.face_count(), 2u * (8u + 4u + 8u) + 8u);
  expect_corners_are_the_corner_darts_vertices(map, updated);
  expect_the_faces_of_the_extraction(map, updated);
}

TEST(FlatMeshVolumes, ASewRebuilds) {
  GMap map = make_hex_grid(2, 1, 1);
  FlatMesh mesh;
  mesh.rebuild(map);
  Dart inner = kNoDart;
  for (Dart d = 0; d < map.capacity() && inner == kNoDart; ++d)
    if (map.is_alive(d) && !map.is_free(3, d)) inner = d;
  const Dart other = map.alpha(3, inner);
  map.unsew(3, inner);
  ASSERT_TRUE(mesh.update(map));
  EXPECT_EQ(mesh.face_count(), 12u);
  map.sew(3, inner, other);
  EXPECT_FALSE(mesh.update(map)) << "a sew: the journal's links are not unsews only";
  EXPECT_EQ(mesh.face_count(), 10u);
}

}  // namespace
}  // namespace morphomap
