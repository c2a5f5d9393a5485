#include "morphomap/clusters/clusters.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

using namespace morphomap;

namespace {
std::vector<std::uint32_t> to_vector(std::span<const std::uint32_t> s) {
  return {s.begin(), s.end()};
}

/// One cluster per face of a grid: point k, face id k.
Clusters per_face(GMap& map) {
  map.enable_cell_ids(kFace);
  const auto faces = static_cast<std::uint32_t>(map.cell_id_capacity(kFace));
  std::vector<std::uint32_t> offsets(faces + 1), items(faces);
  for (std::uint32_t k = 0; k < faces; ++k) {
    offsets[k + 1] = k + 1;
    items[k] = k;
  }
  Clusters c;
  c.assign(kFace, offsets, items, offsets, items);
  c.bind(map);
  return c;
}
}  // namespace

TEST(Clusters, AssignBuildsBothInverseIndices) {
  Clusters c;
  // cluster 0: points {0, 1}, cells {4, 5}; cluster 1: point {1}, cells {5, 6} (overlapping)
  c.assign(kFace, {0, 2, 3}, {0, 1, 1}, {0, 2, 4}, {4, 5, 5, 6});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(to_vector(c.points(0)), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(to_vector(c.cells(1)), (std::vector<std::uint32_t>{5, 6}));
  EXPECT_EQ(to_vector(c.clusters_of_cell(5)), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(to_vector(c.clusters_of_cell(4)), (std::vector<std::uint32_t>{0}));
  EXPECT_TRUE(c.clusters_of_cell(3).empty());
  EXPECT_TRUE(c.clusters_of_cell(1000).empty());
  EXPECT_EQ(to_vector(c.clusters_of_point(1)), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_TRUE(c.cluster_has_cell(1, 6));
  EXPECT_FALSE(c.cluster_has_cell(0, 6));
}

TEST(Clusters, AssignRefusesBadOffsets) {
  Clusters c;
  EXPECT_THROW(c.assign(kFace, {0, 3}, {0, 1}, {0, 1}, {0}), std::invalid_argument);
  EXPECT_THROW(c.assign(kFace, {0, 2, 1}, {0, 1}, {0, 1, 1}, {0}), std::invalid_argument);
  EXPECT_THROW(c.assign(kFace, {0, 1}, {0}, {0, 0, 0}, {}), std::invalid_argument);
}

TEST(Clusters, InheritAddsCellsToTheClustersOfTheirOrigin) {
  Clusters c;
  c.assign(kFace, {0, 1, 2}, {0, 1}, {0, 1, 2}, {0, 1});
  const auto before = c.revision();
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> joins{{7, 0}, {8, 1}, {7, 0}};
  EXPECT_EQ(c.inherit(joins), 2u);
  EXPECT_GT(c.revision(), before);
  EXPECT_EQ(to_vector(c.cells(0)), (std::vector<std::uint32_t>{0, 7}));
  EXPECT_EQ(to_vector(c.cells(1)), (std::vector<std::uint32_t>{1, 8}));
  EXPECT_EQ(to_vector(c.clusters_of_cell(8)), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(c.inherit(joins), 0u);  // already there
}

TEST(Clusters, NeighboursAreClustersSewnAlongTheirDimension) {
  GMap map = make_quad_grid(3, 1);  // faces 0 | 1 | 2
  Clusters c = per_face(map);
  c.rebuild_neighbours(map);
  ASSERT_EQ(c.neighbours().size(), 2u);
  EXPECT_TRUE(c.are_neighbours(0, 1));
  EXPECT_TRUE(c.are_neighbours(2, 1));
  EXPECT_FALSE(c.are_neighbours(0, 2));
  // unsew the edge between quads 0 and 1 (quad 0's darts are 0..7; find the one sewn to quad 1)
  Dart shared = kNoDart;
  for (Dart d = 0; d < 8; ++d)
    if (!map.is_free(2, d) && map.cell_id(kFace, map.alpha(2, d)) == map.cell_id(kFace, Dart{8}))
      shared = d;
  ASSERT_NE(shared, kNoDart);
  map.unsew(2, shared);
  c.rebuild_neighbours(map);
  EXPECT_FALSE(c.are_neighbours(0, 1));
  EXPECT_TRUE(c.are_neighbours(1, 2));
}

TEST(Clusters, SplitCellsAdoptTheClustersOfTheirOrigin) {
  GMap map = make_quad_grid(2, 1);
  Clusters c = per_face(map);
  // a new face cell, as if a split had made it: give it a fresh id and origin 1
  const Dart d = map.add_dart();
  const std::uint32_t id = map.cell_id(kFace, d);
  map.attribute<std::uint32_t>(kFace, Clusters::kOriginAttribute).at_slot(id) = 1;
  EXPECT_EQ(c.adopt_split_cells(map), 1u);
  EXPECT_EQ(to_vector(c.clusters_of_cell(id)), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(map.attribute<std::uint32_t>(kFace, Clusters::kOriginAttribute).at_slot(id), id);
  EXPECT_EQ(c.adopt_split_cells(map), 0u);
}

TEST(Clusters, ClearEmptiesEverything) {
  Clusters c;
  c.assign(kFace, {0, 1}, {3}, {0, 1}, {2});
  c.clear();
  EXPECT_TRUE(c.empty());
  EXPECT_TRUE(c.clusters_of_cell(2).empty());
  EXPECT_TRUE(c.clusters_of_point(3).empty());
}
