// Voxelizing a polygon soup without a 2-map: expected counts are the solids' volumes in voxels
// (boxes aligned with the grid) and the torus's topology, not values from earlier runs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/soup_voxelizer.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using ::testing::HasSubstr;

// Corner i at lo + (i & 1, (i >> 1) & 1, (i >> 2) & 1) * size; faces -x +x -y +y -z +z, outward.
constexpr std::uint32_t kBoxFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};

void add_box(PolygonSoup& soup, glm::vec3 lo, glm::vec3 size, bool reverse_some = false) {
  const auto base = static_cast<std::uint32_t>(soup.positions.size());
  for (int i = 0; i < 8; ++i)
    soup.add_vertex(lo + glm::vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1) * size);
  for (int f = 0; f < 6; ++f) {
    const auto* q = kBoxFaces[f];
    if (reverse_some && f % 2 == 1)  // orientation flips: parity does not care
      soup.add_face({base + q[3], base + q[2], base + q[1], base + q[0]});
    else
      soup.add_face({base + q[0], base + q[1], base + q[2], base + q[3]});
  }
}

VoxelizeOptions unit_voxels() {
  VoxelizeOptions o;
  o.voxel_size = 1.0f;
  return o;
}

// The box's x faces are 2 x 2 squares split along y = z, a diagonal through the voxel centres:
// the rays along it must cross exactly one of the two triangles.
TEST(SoupVoxelize, ClosedBoxGivesItsVolumeInVoxels) {
  for (const bool flips : {false, true}) {
    PolygonSoup soup;
    add_box(soup, glm::vec3(0.0f), glm::vec3(4.0f, 2.0f, 2.0f), flips);
    SoupVoxelizeReport report;
    GMap v = voxelize_soup(soup, unit_voxels(), &report);
    ASSERT_TRUE(v.is_valid());
    EXPECT_EQ(count_cells(v, kVolume), 4u * 2u * 2u);
    EXPECT_EQ(report.triangles, 12u);
    EXPECT_EQ(report.duplicates, 0u);
    VoxelizeOptions half;
    half.resolution = 8;  // voxels of 0.5, centres still on the diagonals
    EXPECT_EQ(voxelize_soup_occupancy(soup, half).count(), 8u * 4u * 4u);
  }
}

TEST(SoupVoxelize, DuplicatedFaceCountsOnce) {
  PolygonSoup soup;
  add_box(soup, glm::vec3(0.0f), glm::vec3(4.0f, 2.0f, 2.0f));
  soup.add_face({0, 4, 6, 2});  // the -x face again, same orientation
  soup.add_face({6, 2, 0, 4});  // and once more, rotated
  EXPECT_THROW(make_surface_from_polygons(soup), MeshImportError);  // not a 2-map
  SoupVoxelizeReport report;
  GMap v = voxelize_soup(soup, unit_voxels(), &report);
  ASSERT_TRUE(v.is_valid());
  EXPECT_EQ(count_cells(v, kVolume), 16u);
  EXPECT_EQ(report.duplicates, 2u * 2u);
}

TEST(SoupVoxelize, NonManifoldEdgeAndTouchingSolids) {
  PolygonSoup edge;  // two cubes sharing only the edge x = y = 2: four faces on that edge
  add_box(edge, glm::vec3(0.0f), glm::vec3(2.0f));
  add_box(edge, glm::vec3(2.0f, 2.0f, 0.0f), glm::vec3(2.0f));
  SurfaceBuildOptions weld;
  weld.weld_equal_positions = true;
  EXPECT_THROW(make_surface_from_polygons(edge, weld), MeshImportError);
  GMap v = voxelize_soup(edge, unit_voxels());
  ASSERT_TRUE(v.is_valid());
  EXPECT_EQ(count_cells(v, kVolume), 16u);
  EXPECT_EQ(count_cells(v, 4), 2u);  // voxels meeting along an edge are not sewn

  PolygonSoup wall;  // two boxes sharing the face x = 2, each closed: the wall is there twice
  add_box(wall, glm::vec3(0.0f), glm::vec3(2.0f));
  add_box(wall, glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(2.0f));
  SoupVoxelizeReport report;
  GMap w = voxelize_soup(wall, unit_voxels(), &report);
  EXPECT_EQ(report.duplicates, 0u);  // opposite orientations: not a duplicate
  EXPECT_EQ(count_cells(w, kVolume), 16u);
  EXPECT_EQ(count_cells(w, 4), 1u);
}

TEST(SoupVoxelize, TorusHasAHole) {
  constexpr double major = 2.0, minor = 0.8;
  constexpr unsigned around = 48, across = 24;
  PolygonSoup soup;
  for (unsigned i = 0; i < around; ++i)
    for (unsigned j = 0; j < across; ++j) {
      const double u = 2.0 * std::numbers::pi * i / around, v = 2.0 * std::numbers::pi * j / across;
      const double r = major + minor * std::cos(v);
      soup.add_vertex(glm::vec3(static_cast<float>(r * std::cos(u)),
                                static_cast<float>(r * std::sin(u)),
                                static_cast<float>(minor * std::sin(v))));
    }
  auto at = [&](unsigned i, unsigned j) { return (i % around) * across + j % across; };
  for (unsigned i = 0; i < around; ++i)
    for (unsigned j = 0; j < across; ++j)
      soup.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  VoxelizeOptions o;
  o.resolution = 36;
  const VoxelGrid grid = voxelize_soup_occupancy(soup, o);
  auto occupied = [&](double x, double y, double z) {
    const glm::dvec3 cell =
        (glm::dvec3(x, y, z) - glm::dvec3(grid.origin)) / double{grid.voxel_size};
    const auto i = static_cast<std::size_t>(cell.x), j = static_cast<std::size_t>(cell.y),
               k = static_cast<std::size_t>(cell.z);
    return grid.occupied[(k * grid.height + j) * grid.width + i] != 0;
  };
  for (double z = -0.7; z <= 0.7; z += 0.1) EXPECT_FALSE(occupied(0.0, 0.0, z)) << z;  // the hole
  EXPECT_TRUE(occupied(major, 0.0, 0.0));
  EXPECT_TRUE(occupied(-major, 0.0, 0.0));
  EXPECT_TRUE(occupied(0.0, major, 0.0));
  // the polyhedral torus is a little thinner than the smooth one; voxels add their own error
  const double volume = grid.count() * std::pow(double{grid.voxel_size}, 3);
  EXPECT_NEAR(volume, 2.0 * std::numbers::pi * std::numbers::pi * major * minor * minor,
              0.06 * 2.0 * std::numbers::pi * std::numbers::pi * major * minor * minor);
  GMap v = voxelize_soup(soup, o);
  ASSERT_TRUE(v.is_valid());
  EXPECT_EQ(count_cells(v, 4), 1u);  // one ring, not pieces
  // a solid torus has Euler characteristic 0 (a ball 1)
  const long euler =
      static_cast<long>(count_cells(v, kVertex)) - static_cast<long>(count_cells(v, kEdge)) +
      static_cast<long>(count_cells(v, kFace)) - static_cast<long>(count_cells(v, kVolume));
  EXPECT_EQ(euler, 0);
}

TEST(SoupVoxelize, LargestComponentOnlyDropsIslands) {
  PolygonSoup soup;  // a 3 x 2 x 2 box, a lone cube apart and one touching it along an edge
  add_box(soup, glm::vec3(0.0f), glm::vec3(3.0f, 2.0f, 2.0f));
  add_box(soup, glm::vec3(5.0f, 0.0f, 0.0f), glm::vec3(1.0f));
  add_box(soup, glm::vec3(3.0f, 2.0f, 0.0f), glm::vec3(1.0f));
  VoxelizeOptions o = unit_voxels();
  EXPECT_EQ(voxelize_soup_occupancy(soup, o).count(), 12u + 1u + 1u);
  o.largest_component_only = true;
  GMap v = voxelize_soup(soup, o);
  ASSERT_TRUE(v.is_valid());
  EXPECT_EQ(count_cells(v, kVolume), 12u);
  EXPECT_EQ(count_cells(v, 4), 1u);
}

TEST(SoupVoxelize, RefusesBadFaces) {
  PolygonSoup soup;
  soup.source = "bad.obj";
  add_box(soup, glm::vec3(0.0f), glm::vec3(1.0f));
  soup.add_face({0, 1, 99});
  try {
    voxelize_soup_occupancy(soup);
    FAIL() << "an out-of-range index must be refused";
  } catch (const VoxelizeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.obj"));
    EXPECT_THAT(e.what(), HasSubstr("vertex 99"));
  }
  PolygonSoup empty;
  EXPECT_THROW(voxelize_soup_occupancy(empty), VoxelizeError);
}

}  // namespace
}  // namespace morphomap
