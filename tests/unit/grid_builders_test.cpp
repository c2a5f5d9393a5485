#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

// A W x H grid of quads is a disc: V = (W+1)(H+1), E = W(H+1) + H(W+1), F = W H, chi = 1.
TEST(QuadGrid, CellCountsFollowTheGridFormulas) {
  for (auto [w, h] : {std::pair{1u, 1u}, {3u, 2u}, {17u, 5u}}) {
    const GMap m = make_quad_grid(w, h);
    ASSERT_TRUE(m.is_valid()) << m.validate().message;
    const auto counts = cell_counts(m);
    EXPECT_EQ(counts[0], (w + 1) * (h + 1));
    EXPECT_EQ(counts[1], w * (h + 1) + h * (w + 1));
    EXPECT_EQ(counts[2], w * h);
    EXPECT_EQ(counts[3], 1u);
    const auto euler = euler_characteristics(m);
    ASSERT_EQ(euler.size(), 1u);
    EXPECT_EQ(euler[0].characteristic, 1);
  }
}

TEST(QuadGrid, VertexIdsAgreeWithPositions) {
  const GMap m0 = make_quad_grid(4, 3);
  GMap m = m0;
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  // every dart of a vertex orbit sees the same position, and the ids are the orbits
  foreach_cell(m, kVertex, [&](Dart v) {
    foreach_dart_of_cell(m, kVertex, v, [&](Dart x) { EXPECT_EQ(pos[x], pos[v]); });
  });
  // alpha_0 moves to the other end of an edge: one unit away on the grid
  foreach_dart(m, [&](Dart d) { EXPECT_FLOAT_EQ(glm::length(pos[m.alpha(0, d)] - pos[d]), 1.0f); });
}

// A box of W x H x D hexahedra: V = (W+1)(H+1)(D+1), volumes W H D, one component, chi = 1.
TEST(HexGrid, CellCountsFollowTheGridFormulas) {
  for (auto [w, h, d] : {std::tuple{1u, 1u, 1u}, {2u, 3u, 4u}}) {
    const GMap m = make_hex_grid(w, h, d);
    ASSERT_TRUE(m.is_valid()) << m.validate().message;
    const auto counts = cell_counts(m);
    EXPECT_EQ(counts[0], (w + 1) * (h + 1) * (d + 1));
    EXPECT_EQ(counts[1], w * (h + 1) * (d + 1) + h * (w + 1) * (d + 1) + d * (w + 1) * (h + 1));
    EXPECT_EQ(counts[2], (w + 1) * h * d + (h + 1) * w * d + (d + 1) * w * h);
    EXPECT_EQ(counts[3], w * h * d);
    EXPECT_EQ(counts[4], 1u);
    EXPECT_EQ(euler_characteristics(m)[0].characteristic, 1);
  }
}

TEST(HexGrid, OccupancySelectsVoxelsAndSplitsComponents) {
  HexGridOptions o;
  o.width = 3;
  o.height = 1;
  o.depth = 1;
  o.occupied = {1, 0, 1};  // two cubes with a gap
  const GMap m = make_hex_grid(o);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, 3), 2u);
  EXPECT_EQ(count_cells(m, 4), 2u);
  EXPECT_EQ(count_cells(m, 0), 16u);
}

}  // namespace
}  // namespace morphomap
