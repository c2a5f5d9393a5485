#pragma once
// Independent oracles on a triangle soup, for the voxel solids of issue 26: distances by CGAL's
// AABB tree (not the SDK's TriangleLocator), the generalized winding number by brute force, and
// the percentile of a sample. Header-only; the including test links CGAL::CGAL.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <list>
#include <numbers>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::oracle {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalTriangle = Kernel::Triangle_3;
using CgalTree = CGAL::AABB_tree<CGAL::AABB_traits<
    Kernel, CGAL::AABB_triangle_primitive<Kernel, std::vector<CgalTriangle>::const_iterator>>>;

/// The soup's faces as fans of triangles of non-zero area.
inline std::vector<CgalTriangle> triangles_of(const PolygonSoup& soup) {
  std::vector<CgalTriangle> out;
  auto point = [&](std::uint32_t v) {
    const glm::vec3& p = soup.positions[v];
    return Kernel::Point_3(p.x, p.y, p.z);
  };
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      const CgalTriangle t(point(face[0]), point(face[i]), point(face[i + 1]));
      if (!t.is_degenerate()) out.push_back(t);
    }
  }
  return out;
}

class SurfaceDistance {
 public:
  explicit SurfaceDistance(const PolygonSoup& soup) : triangles_(triangles_of(soup)) {
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
    (void)(*this)(glm::dvec3(0.0));  // builds the search tree now: later queries only read
    const auto box = tree_.bbox();
    diagonal_ =
        std::sqrt(std::pow(box.xmax() - box.xmin(), 2) + std::pow(box.ymax() - box.ymin(), 2) +
                  std::pow(box.zmax() - box.zmin(), 2));
  }
  double operator()(const glm::dvec3& p) const {
    return std::sqrt(tree_.squared_distance(Kernel::Point_3(p.x, p.y, p.z)));
  }
  double diagonal() const { return diagonal_; }

  /// Generalized winding number (Jacobson et al. 2013): the triangles' solid angles at p over
  /// 4 pi (van Oosterom and Strackee's formula); about +-1 inside a closed soup, 0 outside.
  double winding_number(const glm::dvec3& p) const {
    double sum = 0.0;
    for (const CgalTriangle& t : triangles_) {
      glm::dvec3 c[3];
      for (int i = 0; i < 3; ++i) c[i] = glm::dvec3(t[i].x(), t[i].y(), t[i].z()) - p;
      const double la = glm::length(c[0]), lb = glm::length(c[1]), lc = glm::length(c[2]);
      const double det = glm::dot(c[0], glm::cross(c[1], c[2]));
      const double div = la * lb * lc + glm::dot(c[0], c[1]) * lc + glm::dot(c[0], c[2]) * lb +
                         glm::dot(c[1], c[2]) * la;
      sum += 2.0 * std::atan2(det, div);
    }
    return sum / (4.0 * std::numbers::pi);
  }

 private:
  std::vector<CgalTriangle> triangles_;
  CgalTree tree_;
  double diagonal_ = 0.0;
};

/// The q-quantile (0..1) of the values, nearest rank.
inline double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace morphomap::oracle
