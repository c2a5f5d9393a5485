// remove_cells: validity, and cell counts derived from what the removed cells leave behind.
#include <gtest/gtest.h>

#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/remove_cells.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

std::size_t free_darts(const GMap& m, unsigned i) {
  std::size_t n = 0;
  foreach_dart(m, [&](Dart d) {
    if (m.is_free(i, d)) ++n;
  });
  return n;
}

Dart dart_at(GMap& m, const glm::vec3& p) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (Dart d = 0; d < m.capacity(); ++d)
    if (m.is_alive(d) && pos[d] == p) return d;
  ADD_FAILURE() << "no vertex there";
  return 0;
}

using Counts = std::vector<std::size_t>;  // vertices, edges, faces, (volumes,) components

// 3 x 3 quads minus the middle one: the 16 vertices and 24 edges stay (the hole's edges and
// corners belong to the neighbours), 8 faces, one component with a hole (V - E + F = 0), and the
// hole adds its 4 edges x 2 darts to the boundary.
TEST(RemoveCells, AFaceLeavesAHoleInAQuadGrid) {
  GMap m = make_quad_grid(3, 3);
  const Dart middle = 8 * (1 * 3 + 1);
  const RemovedCells r = remove_cells(m, kFace, std::vector<Dart>{middle, middle + 3});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(r.cells, 1u);  // two darts of one face remove it once
  EXPECT_EQ(r.darts, 8u);
  EXPECT_EQ(cell_counts(m), (Counts{16, 24, 8, 1}));
  EXPECT_EQ(free_darts(m, 2), 2u * 12 + 2u * 4);
  EXPECT_EQ(m.dart_count(), 8u * 8);
}

// 2 x 2 quads minus two diagonal ones: the two corners they alone held go, their 4 outer edges go,
// and the centre vertex, now held by two faces that share no edge, becomes two vertices.
TEST(RemoveCells, DiagonalFacesSplitTheVertexBetweenThem) {
  GMap m = make_quad_grid(2, 2);
  remove_cells(m, kFace, std::vector<Dart>{0, 8 * 3});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(cell_counts(m), (Counts{9 - 2 + 1, 12 - 4, 2, 2}));
  // both halves of the centre kept its position
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::size_t at_centre = 0;
  foreach_cell(m, kVertex, [&](Dart v) { at_centre += pos[v] == glm::vec3(1, 1, 0); });
  EXPECT_EQ(at_centre, 2u);
}

// The middle of 3 x 3 x 3 cubes: its faces, edges and vertices stay with the 26 neighbours, the
// solid gets a cavity (V - E + F - C = 2: a ball minus a ball) lined by 6 faces x 8 free darts.
TEST(RemoveCells, AVolumeLeavesACavityInAHexGrid) {
  GMap m = make_hex_grid(3, 3, 3);
  const Dart middle = 48 * (9 + 3 + 1);
  remove_cells(m, kVolume, std::vector<Dart>{middle + 17});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const Counts c = cell_counts(m);
  EXPECT_EQ(c, (Counts{64, 144, 108, 26, 1}));
  EXPECT_EQ(static_cast<long long>(c[0]) - c[1] + c[2] - c[3], 2);
  EXPECT_EQ(free_darts(m, 3), 8u * 54 + 8u * 6);
}

// Cells sewn to each other, removed in one batch, are unsewn from each other as well.
TEST(RemoveCells, NeighboursRemovedTogether) {
  GMap m = make_hex_grid(3, 1, 1);
  remove_cells(m, kVolume, std::vector<Dart>{0, 48});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(cell_counts(m), (Counts{8, 12, 6, 1, 1}));
}

// Lower dimensions: the shared edge of two quads goes (its 4 darts), leaving both quads open
// along alpha_1 there; its two end vertices were each held by both quads through that edge only,
// so each splits in two; the two quads are no longer connected.
TEST(RemoveCells, AnEdgeOpensTheFacesAroundIt) {
  GMap m = make_quad_grid(2, 1);
  const Dart shared = dart_at(m, glm::vec3(1, 0, 0));  // the bottom middle vertex
  // the dart of that vertex whose edge goes up to (1, 1)
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  Dart up = kNoDart;
  foreach_dart_of_cell(m, kVertex, shared, [&](Dart x) {
    if (pos[m.alpha(0, x)] == glm::vec3(1, 1, 0)) up = x;
  });
  ASSERT_NE(up, kNoDart);
  const RemovedCells r = remove_cells(m, kEdge, std::vector<Dart>{up});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(r.darts, 4u);
  EXPECT_EQ(cell_counts(m), (Counts{8, 6, 2, 2}));
  EXPECT_EQ(free_darts(m, 1), 4u);
}

// A vertex of a 2-map: the interior vertex of 2 x 2 quads takes its 8 darts (2 per quad); the
// 4 edges through it stay, each with its other half, and the quads stay joined by those edges.
TEST(RemoveCells, AVertexOpensItsFaces) {
  GMap m = make_quad_grid(2, 2);
  remove_cells(m, kVertex, std::vector<Dart>{dart_at(m, glm::vec3(1, 1, 0))});
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(cell_counts(m), (Counts{8, 12, 4, 1}));
  EXPECT_EQ(free_darts(m, 0), 8u);
  EXPECT_EQ(m.dart_count(), 32u - 8);
}

TEST(RemoveCells, RefusesTouchingNothing) {
  GMap m = make_quad_grid(2, 2);
  remove_cells(m, kFace, std::vector<Dart>{0});
  const std::size_t darts = m.dart_count();
  EXPECT_THROW(remove_cells(m, kFace, std::vector<Dart>{8, 3}), TopologyError);  // 3 was removed
  EXPECT_THROW(remove_cells(m, 3, std::vector<Dart>{8}), TopologyError);
  EXPECT_EQ(m.dart_count(), darts);
  EXPECT_TRUE(m.is_valid());
}

}  // namespace
}  // namespace morphomap
