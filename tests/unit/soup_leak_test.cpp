// No leaks (issue 26): the soup voxelizer keeps no voxel outside the source and farther than one
// voxel from it. The oracle does not use the voxelizer's ray test: voxel centres farther than half
// a voxel from the surface (CGAL's AABB tree) form face-connected regions that no segment between
// two of their centres can cross the surface in, so each region is wholly inside or outside; the
// generalized winding number at one centre of each region says which.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <vector>

#include <tbb/parallel_for.h>

#include "dragon_mesh.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/soup_voxelizer.hpp"
#include "surface_oracle.hpp"

namespace morphomap {
namespace {

namespace fs = std::filesystem;

struct LeakCount {
  std::size_t occupied = 0;
  std::size_t outside_far = 0;  // occupied, outside, farther than one voxel from the surface
  std::size_t inside_far = 0;   // empty, inside, farther than one voxel from the surface
  std::size_t regions = 0;
};

/// Face-connected regions of the flagged voxels: a label per voxel (~0 when not flagged), and
/// the first voxel of each region.
std::vector<std::size_t> label_regions(const VoxelGrid& g, const std::vector<std::uint8_t>& flag,
                                       std::vector<std::uint32_t>& label) {
  const std::size_t W = g.width, H = g.height, D = g.depth;
  label.assign(flag.size(), ~std::uint32_t{0});
  std::vector<std::size_t> first, stack;
  for (std::size_t s = 0; s < flag.size(); ++s) {
    if (!flag[s] || label[s] != ~std::uint32_t{0}) continue;
    const auto id = static_cast<std::uint32_t>(first.size());
    first.push_back(s);
    label[s] = id;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      const std::size_t x = v % W, y = v / W % H, z = v / (W * H);
      const bool ok[6] = {x > 0, x + 1 < W, y > 0, y + 1 < H, z > 0, z + 1 < D};
      const std::size_t next[6] = {v - 1, v + 1, v - W, v + W, v - W * H, v + W * H};
      for (int k = 0; k < 6; ++k)
        if (ok[k] && flag[next[k]] && label[next[k]] == ~std::uint32_t{0}) {
          label[next[k]] = id;
          stack.push_back(next[k]);
        }
    }
  }
  return first;
}

LeakCount count_leaks(const VoxelGrid& g, const oracle::SurfaceDistance& surface) {
  const double s = g.voxel_size;
  const std::size_t W = g.width, H = g.height, n = g.occupied.size();
  auto centre = [&](std::size_t v) {
    return glm::dvec3(g.origin) +
           (glm::dvec3(double(v % W), double(v / W % H), double(v / (W * H))) + 0.5) * s;
  };
  std::vector<double> distance(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) { distance[v] = surface(centre(v)); });
  std::vector<std::uint8_t> far(n);
  for (std::size_t v = 0; v < n; ++v) far[v] = distance[v] > 0.5 * s ? 1 : 0;
  std::vector<std::uint32_t> label;
  const std::vector<std::size_t> first = label_regions(g, far, label);
  std::vector<std::uint8_t> inside(first.size());
  tbb::parallel_for(std::size_t{0}, first.size(), [&](std::size_t r) {
    inside[r] = std::abs(surface.winding_number(centre(first[r]))) > 0.5 ? 1 : 0;
  });
  LeakCount c;
  c.regions = first.size();
  for (std::size_t v = 0; v < n; ++v) {
    c.occupied += g.occupied[v] ? 1 : 0;
    if (distance[v] <= s) continue;
    if (g.occupied[v] && !inside[label[v]]) ++c.outside_far;
    if (!g.occupied[v] && inside[label[v]]) ++c.inside_far;
  }
  return c;
}

void expect_no_leaks(const fs::path& file) {
  PolygonSoup soup = read_polygon_soup(file);
  soup.source = file.string();
  const oracle::SurfaceDistance surface(soup);
  for (const unsigned r : {32u, 64u, 128u}) {
    VoxelizeOptions options;
    options.resolution = r;
    const LeakCount c = count_leaks(voxelize_soup_occupancy(soup, options), surface);
    std::cout << file.filename().string() << " at " << r << ": " << c.occupied << " voxels, "
              << c.outside_far << " outside and over a voxel from the surface, " << c.inside_far
              << " missing inside (" << c.regions << " regions)\n";
    EXPECT_EQ(c.outside_far, 0u) << "resolution " << r;
    EXPECT_EQ(c.inside_far, 0u) << "resolution " << r;
  }
}

TEST(SoupLeaks, BumpySphereHasNoVoxelFarOutside) {
  expect_no_leaks(fs::path(MORPHOMAP_TEST_MESH_DIR) / "bumpy_sphere.obj");
}

TEST(SoupLeaks, DragonHasNoVoxelFarOutside) {
  MORPHOMAP_REQUIRE_DRAGON(mesh);
  expect_no_leaks(mesh);
}

}  // namespace
}  // namespace morphomap
