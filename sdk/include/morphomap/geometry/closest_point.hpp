#pragma once
// The closest point of a triangle soup to a query point: the triangles' corners in structure-of-
// arrays form, bucketed in a uniform grid over their bounding box; a query visits the grid cells
// ring by ring around the point and stops when no unvisited cell can hold a closer triangle.
// Built once (a solid fitted to its source at rest), queried from many threads (const).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap {

/// The closest point of triangle (a, b, c) to p (Voronoi regions of the corners, edges and face).
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c);

struct ClosestPoint {
  glm::dvec3 point{0.0};
  double distance = 0.0;
  std::uint32_t triangle = 0;  // index in the locator's triangles
};

class TriangleLocator {
 public:
  /// The soup's faces as triangle fans (triangles of no area left out: their points lie on others).
  /// Refuses (std::invalid_argument) a soup without faces or with out-of-range indices.
  explicit TriangleLocator(const PolygonSoup& soup);

  std::size_t triangles() const { return ax_.size(); }
  /// The closest point of the soup to p; exact (every triangle that could be closer is tested).
  ClosestPoint closest(const glm::dvec3& p) const;
  /// The diagonal of the triangles' bounding box.
  double diagonal() const;

 private:
  void add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);
  void build_buckets();
  std::size_t cell_of(double coordinate, int axis) const;
  void test_shell(const glm::dvec3& p, const std::size_t (&centre)[3], std::size_t ring,
                  ClosestPoint& best) const;

  // corners of triangle t: (ax_[t], ay_[t], az_[t]), (bx_, ...), (cx_, ...)
  std::vector<double> ax_, ay_, az_, bx_, by_, bz_, cx_, cy_, cz_;
  glm::dvec3 lo_{0.0}, hi_{0.0};
  double cell_ = 1.0;
  std::size_t n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_;  // CSR: cell k holds items[start[k] .. start[k + 1])
  std::vector<std::uint32_t> items_;
};

}  // namespace morphomap
