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

// Checks a unit-cell, origin-0 occupancy grid: valid, one vertex id per vertex orbit, the expected
// vertex and edge counts, and every dart's position a corner of its own voxel (from the voxel
// coordinates, independent of the vertex numbering).
void expect_vertex_ids_follow_orbits(GMap m, const HexGridOptions& o, std::size_t expected_vertices,
                                     std::size_t expected_edges) {
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(count_cells(m, kVertex), expected_vertices);
  EXPECT_EQ(m.cell_id_count(kVertex), count_cells(m, kVertex));
  EXPECT_EQ(count_cells(m, 1), expected_edges);
  // every vertex's position is its grid point: each hexahedron's 8 corners, from its voxel
  // coordinates (hexahedra are numbered in voxel order), are the positions its darts see
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::size_t hex = 0;
  for (std::size_t v = 0; v < o.occupied.size(); ++v) {
    if (!o.occupied[v]) continue;
    const glm::vec3 lo(static_cast<float>(v % o.width),
                       static_cast<float>((v / o.width) % o.height),
                       static_cast<float>(v / (o.width * o.height)));
    for (Dart d = static_cast<Dart>(48 * hex); d < 48 * (hex + 1); ++d) {
      const glm::vec3 local = pos[d] - lo;  // origin 0, unit cells: a corner of the unit cube
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_TRUE(local[axis] == 0.0f || local[axis] == 1.0f) << "dart " << d;
      // alpha_0 reaches the other end of the edge, one unit away
      EXPECT_FLOAT_EQ(glm::length(pos[m.alpha(0, d)] - pos[d]), 1.0f);
    }
    ++hex;
  }
  // the darts of one vertex orbit all see one position, and distinct orbits have distinct ids
  foreach_cell(m, kVertex, [&](Dart c) {
    foreach_dart_of_cell(m, kVertex, c, [&](Dart x) {
      EXPECT_EQ(pos[x], pos[c]);
      EXPECT_EQ(m.cell_id(kVertex, x), m.cell_id(kVertex, c));
    });
  });
}

// Two cubes sharing only an edge (voxels (0,0,0) and (1,1,0) of a 2x2x1 grid): no face is shared,
// so nothing is sewn: 2 x 8 = 16 vertex orbits (the shared edge's 2 end points are 2 orbits each)
// and 2 x 12 = 24 edge orbits (the shared edge is 2), though only 14 grid points are used.
TEST(HexGrid, VoxelsSharingOnlyAnEdgeHaveSeparateVertexOrbits) {
  HexGridOptions o;
  o.width = 2;
  o.height = 2;
  o.depth = 1;
  o.occupied = {1, 0, 0, 1};
  expect_vertex_ids_follow_orbits(make_hex_grid(o), o, 16, 24);
}

// Two cubes sharing only a corner (voxels (0,0,0) and (1,1,1) of a 2x2x2 grid): 15 grid points,
// but 2 x 8 = 16 vertex orbits and 24 edges.
TEST(HexGrid, VoxelsSharingOnlyACornerHaveSeparateVertexOrbits) {
  HexGridOptions o;
  o.width = 2;
  o.height = 2;
  o.depth = 2;
  o.occupied = {1, 0, 0, 0, 0, 0, 0, 1};
  expect_vertex_ids_follow_orbits(make_hex_grid(o), o, 16, 24);
}

// A diagonal staircase of n cubes (x, x, 0) in an n x n x 1 grid: consecutive cubes share only an
// edge, so no two are sewn: 8 n vertex orbits and 12 n edge orbits.
TEST(HexGrid, DiagonalStaircaseIsOneComponentPerCube) {
  const unsigned n = 4;
  HexGridOptions o;
  o.width = n;
  o.height = n;
  o.depth = 1;
  o.occupied.assign(n * n, 0);
  for (unsigned x = 0; x < n; ++x) o.occupied[x * n + x] = 1;
  const GMap m = make_hex_grid(o);
  expect_vertex_ids_follow_orbits(m, o, 8 * n, 12 * n);
  EXPECT_EQ(count_cells(m, 4), n);
}

// An L of three face-connected cubes (0,0,0), (1,0,0), (1,1,0): every shared grid point is one
// orbit. Per layer z = 0, 1 the L uses 8 of the 9 points and 5 + 5 edges along x and y; plus one
// vertical edge per point: V = 16, E = 20 + 8 = 28.
TEST(HexGrid, FaceConnectedLSharesItsPoints) {
  HexGridOptions o;
  o.width = 2;
  o.height = 2;
  o.depth = 1;
  o.occupied = {1, 1, 0, 1};
  expect_vertex_ids_follow_orbits(make_hex_grid(o), o, 16, 28);
}

// Random occupancies mix every kind of contact at one point (face, edge-only, corner-only): the
// ids must still be exactly the orbits, with each orbit's darts at one grid point.
TEST(HexGrid, RandomOccupancyVertexIdsAreTheOrbits) {
  std::uint32_t state = 12345;
  auto next_bit = [&] {
    state = state * 1664525u + 1013904223u;  // LCG: deterministic and independent of the library
    return static_cast<std::uint8_t>((state >> 16) & 1u);
  };
  for (int trial = 0; trial < 20; ++trial) {
    HexGridOptions o;
    o.width = 4;
    o.height = 3;
    o.depth = 5;
    o.occupied.resize(o.width * o.height * o.depth);
    for (auto& flag : o.occupied) flag = next_bit();
    o.occupied[0] = 1;  // never empty
    GMap m = make_hex_grid(o);
    ASSERT_TRUE(m.is_valid()) << "trial " << trial << ": " << m.validate().message;
    EXPECT_EQ(m.cell_id_count(kVertex), count_cells(m, kVertex));
    auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
    foreach_cell(m, kVertex, [&](Dart c) {
      foreach_dart_of_cell(m, kVertex, c, [&](Dart x) { EXPECT_EQ(pos[x], pos[c]); });
    });
    foreach_dart(m,
                 [&](Dart d) { EXPECT_FLOAT_EQ(glm::length(pos[m.alpha(0, d)] - pos[d]), 1.0f); });
  }
}

}  // namespace
}  // namespace morphomap
