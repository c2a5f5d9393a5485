// The closest point of a triangle and of a soup: checked against dense sampling of the triangle
// (no point of it is nearer) and against every triangle of the soup (the bucket search misses
// none).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "morphomap/geometry/closest_point.hpp"

namespace morphomap {
namespace {

glm::dvec3 random_point(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), u(rng)};
}

TEST(ClosestPoint, NoSampleOfTheTriangleIsNearer) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 a = random_point(rng, 1.0), b = random_point(rng, 1.0),
                     c = random_point(rng, 1.0), p = random_point(rng, 2.0);
    const glm::dvec3 q = closest_point_on_triangle(p, a, b, c);
    // q lies in the triangle: its barycentric coordinates are all >= 0 and sum to 1
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double area = glm::dot(n, n);
    const double u = glm::dot(glm::cross(c - b, q - b), n) / area,
                 v = glm::dot(glm::cross(a - c, q - c), n) / area,
                 w = glm::dot(glm::cross(b - a, q - a), n) / area;
    EXPECT_NEAR(u + v + w, 1.0, 1e-9);
    EXPECT_GE(std::min({u, v, w}), -1e-9);
    EXPECT_NEAR(glm::dot(q - a, n), 0.0, 1e-9 * std::sqrt(area));
    const double best = glm::distance(p, q);
    constexpr int kSteps = 60;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double s = double(i) / kSteps, t = double(j) / kSteps;
        const glm::dvec3 sample = a + (b - a) * s + (c - a) * t;
        ASSERT_GE(glm::distance(p, sample), best - 1e-12) << "trial " << trial;
      }
  }
}

TEST(ClosestPoint, LocatorFindsTheNearestOfAllTriangles) {
  PolygonSoup soup;
  // 300 random triangles in five clusters along the diagonal; queries near, between and far
  std::mt19937 rng(11);
  for (int k = 0; k < 300; ++k) {
    const auto base = static_cast<std::uint32_t>(soup.positions.size());
    for (int i = 0; i < 3; ++i)
      soup.add_vertex(glm::vec3(random_point(rng, 1.0)) + glm::vec3(k % 5));
    soup.add_face({base, base + 1, base + 2});
  }
  const TriangleLocator locator(soup);
  ASSERT_EQ(locator.triangles(), 300u);
  for (int trial = 0; trial < 500; ++trial) {
    const glm::dvec3 p = random_point(rng, 8.0) + 2.0;
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < soup.face_count(); ++f) {
      const auto face = soup.face(f);
      brute = std::min(
          brute, glm::distance(p, closest_point_on_triangle(p, glm::dvec3(soup.positions[face[0]]),
                                                            glm::dvec3(soup.positions[face[1]]),
                                                            glm::dvec3(soup.positions[face[2]]))));
    }
    const ClosestPoint found = locator.closest(p);
    EXPECT_NEAR(found.distance, brute, 1e-12) << "trial " << trial;
    EXPECT_NEAR(glm::distance(found.point, p), found.distance, 1e-12);
  }
}

}  // namespace
}  // namespace morphomap
