// prune_dead_cells: the clusters lose exactly the cells the map no longer has, nothing else.
#include <gtest/gtest.h>

#include <vector>

#include "morphomap/clusters/prune.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/remove_cells.hpp"

namespace morphomap {
namespace {

// 2 x 2 quads (quad q owns darts [8q, 8q + 8)): cluster 0 holds quads 0 and 1, cluster 1 quads 2
// and 3, with weights.
Clusters two_rows(GMap& map) {
  Clusters clusters;
  map.enable_cell_ids(kFace);
  const auto face = [&](Dart q) { return map.cell_id(kFace, 8 * q); };
  clusters.assign(kFace, {0, 1, 2}, {0, 1}, {0, 2, 4}, {face(0), face(1), face(2), face(3)});
  clusters.set_cell_weights({0.5f, 0.25f, 1.0f, 0.75f});
  clusters.bind(map);
  clusters.rebuild_neighbours(map);
  return clusters;
}

TEST(PruneDeadCells, DropsRemovedCellsAndKeepsTheOthersWeights) {
  GMap map = make_quad_grid(2, 2);
  Clusters clusters = two_rows(map);
  const std::uint32_t kept = map.cell_id(kFace, 0);
  EXPECT_EQ(prune_dead_cells(clusters, map), 0u);  // nothing removed yet
  remove_cells(map, kFace, std::vector<Dart>{8});
  EXPECT_EQ(prune_dead_cells(clusters, map), 1u);
  const auto as_vector = [](auto span) { return std::vector(span.begin(), span.end()); };
  EXPECT_EQ(as_vector(clusters.cells(0)), std::vector<std::uint32_t>{kept});
  EXPECT_EQ(clusters.cells(1).size(), 2u);
  ASSERT_TRUE(clusters.has_cell_weights());
  EXPECT_EQ(as_vector(clusters.cell_weights(0)), std::vector<float>{0.5f});
  EXPECT_EQ(as_vector(clusters.cell_weights(1)), (std::vector<float>{1.0f, 0.75f}));
  EXPECT_EQ(as_vector(clusters.points(1)), std::vector<std::uint32_t>{1});
  // quad 0 still shares an edge with quad 2
  EXPECT_TRUE(clusters.are_neighbours(0, 1));
}

TEST(PruneDeadCells, AClusterLeftWithoutCellsHasNoNeighbours) {
  GMap map = make_quad_grid(2, 2);
  Clusters clusters = two_rows(map);
  remove_cells(map, kFace, std::vector<Dart>{0, 8});
  EXPECT_EQ(prune_dead_cells(clusters, map), 2u);
  EXPECT_TRUE(clusters.cells(0).empty());
  EXPECT_EQ(clusters.size(), 2u);  // the cluster and its point stay
  EXPECT_TRUE(clusters.neighbours().empty());
}

}  // namespace
}  // namespace morphomap
