#include "morphomap/geometry/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace morphomap {

glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c) {
  // Barycentric regions: a corner when p projects beyond both of its edges, an edge when p lies
  // outside it and between its ends, the face otherwise (triangles of non-zero area).
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = va + vb + vc;
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

TriangleLocator::TriangleLocator(const PolygonSoup& soup) {
  const std::size_t vertices = soup.positions.size();
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    for (const std::uint32_t v : face)
      if (v >= vertices)
        throw std::invalid_argument(soup.source + ": face " + std::to_string(f) +
                                    " refers to vertex " + std::to_string(v) + " of " +
                                    std::to_string(vertices));
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      add_triangle(soup.positions[face[0]], soup.positions[face[i]], soup.positions[face[i + 1]]);
  }
  if (ax_.empty()) throw std::invalid_argument(soup.source + ": no triangle of non-zero area");
  build_buckets();
}

void TriangleLocator::add_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 da(a), db(b), dc(c);
  if (glm::length(glm::cross(db - da, dc - da)) == 0.0) return;  // no area: its edges are others'
  ax_.push_back(da.x), ay_.push_back(da.y), az_.push_back(da.z);
  bx_.push_back(db.x), by_.push_back(db.y), bz_.push_back(db.z);
  cx_.push_back(dc.x), cy_.push_back(dc.y), cz_.push_back(dc.z);
}

std::size_t TriangleLocator::cell_of(double coordinate, int axis) const {
  const double i = std::floor((coordinate - lo_[axis]) / cell_);
  const double last = static_cast<double>(n_[axis] - 1);
  return static_cast<std::size_t>(std::clamp(i, 0.0, last));
}

void TriangleLocator::build_buckets() {
  const std::size_t t = ax_.size();
  lo_ = glm::dvec3(std::numeric_limits<double>::max());
  hi_ = -lo_;
  for (std::size_t i = 0; i < t; ++i)
    for (const glm::dvec3 q :
         {glm::dvec3(ax_[i], ay_[i], az_[i]), glm::dvec3(bx_[i], by_[i], bz_[i]),
          glm::dvec3(cx_[i], cy_[i], cz_[i])}) {
      lo_ = glm::min(lo_, q);
      hi_ = glm::max(hi_, q);
    }
  // about one triangle per cell over the box, at most 256 cells along an axis
  const glm::dvec3 extent = glm::max(hi_ - lo_, glm::dvec3(1e-12));
  const double longest = std::max({extent.x, extent.y, extent.z});
  cell_ =
      std::max(std::cbrt(extent.x * extent.y * extent.z / static_cast<double>(t)), longest / 256.0);
  for (int a = 0; a < 3; ++a)
    n_[a] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(extent[a] / cell_)));
  const std::size_t cells = n_[0] * n_[1] * n_[2];
  // two passes over the triangles' boxes: count per cell, then fill (CSR)
  cell_start_.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t k = 0; k < cells; ++k) cell_start_[k + 1] += cell_start_[k];
      items_.resize(cell_start_[cells]);
    }
    std::vector<std::uint32_t> fill(pass == 1 ? cell_start_.begin() : cell_start_.end(),
                                    cell_start_.end());
    for (std::size_t i = 0; i < t; ++i) {
      std::size_t from[3], to[3];
      for (int a = 0; a < 3; ++a) {
        const double x[3] = {a == 0   ? ax_[i]
                             : a == 1 ? ay_[i]
                                      : az_[i],
                             a == 0   ? bx_[i]
                             : a == 1 ? by_[i]
                                      : bz_[i],
                             a == 0   ? cx_[i]
                             : a == 1 ? cy_[i]
                                      : cz_[i]};
        from[a] = cell_of(std::min({x[0], x[1], x[2]}), a);
        to[a] = cell_of(std::max({x[0], x[1], x[2]}), a);
      }
      for (std::size_t z = from[2]; z <= to[2]; ++z)
        for (std::size_t y = from[1]; y <= to[1]; ++y)
          for (std::size_t x = from[0]; x <= to[0]; ++x) {
            const std::size_t k = (z * n_[1] + y) * n_[0] + x;
            if (pass == 0)
              ++cell_start_[k + 1];
            else
              items_[fill[k]++] = static_cast<std::uint32_t>(i);
          }
    }
  }
}

void TriangleLocator::test_shell(const glm::dvec3& p, const std::size_t (&centre)[3],
                                 std::size_t ring, ClosestPoint& best) const {
  auto visit = [&](std::size_t x, std::size_t y, std::size_t z) {
    const std::size_t k = (z * n_[1] + y) * n_[0] + x;
    for (std::uint32_t j = cell_start_[k]; j < cell_start_[k + 1]; ++j) {
      const std::uint32_t t = items_[j];
      const glm::dvec3 q = closest_point_on_triangle(
          p, {ax_[t], ay_[t], az_[t]}, {bx_[t], by_[t], bz_[t]}, {cx_[t], cy_[t], cz_[t]});
      const double d = glm::distance(p, q);
      if (d < best.distance) best = {q, d, t};
    }
  };
  // the cells at Chebyshev distance `ring` from the centre cell, clipped to the grid
  std::size_t from[3], to[3];
  for (int a = 0; a < 3; ++a) {
    from[a] = centre[a] >= ring ? centre[a] - ring : 0;
    to[a] = std::min(centre[a] + ring, n_[a] - 1);
  }
  auto on_shell = [&](std::size_t i, int a) {
    return i + ring == centre[a] || i == centre[a] + ring;
  };
  for (std::size_t z = from[2]; z <= to[2]; ++z)
    for (std::size_t y = from[1]; y <= to[1]; ++y) {
      if (on_shell(z, 2) || on_shell(y, 1)) {
        for (std::size_t x = from[0]; x <= to[0]; ++x) visit(x, y, z);
        continue;
      }
      // inside the shell's yz square: only its two x ends are on the shell
      if (on_shell(from[0], 0)) visit(from[0], y, z);
      if (ring > 0 && on_shell(to[0], 0)) visit(to[0], y, z);
    }
}

ClosestPoint TriangleLocator::closest(const glm::dvec3& p) const {
  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t centre[3] = {cell_of(p.x, 0), cell_of(p.y, 1), cell_of(p.z, 2)};
  const std::size_t rings = std::max({n_[0], n_[1], n_[2]});
  for (std::size_t ring = 0; ring <= rings; ++ring) {
    test_shell(p, centre, ring, best);
    // no triangle outside the block of cells visited so far is nearer than its nearest face
    // (sides of the block that reach the grid's end have nothing beyond them)
    double bound = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (centre[a] > ring) bound = std::min(bound, p[a] - (lo_[a] + (centre[a] - ring) * cell_));
      if (centre[a] + ring + 1 < n_[a])
        bound = std::min(bound, lo_[a] + (centre[a] + ring + 1) * cell_ - p[a]);
    }
    if (best.distance <= bound) break;
  }
  return best;
}

double TriangleLocator::diagonal() const {
  return glm::distance(lo_, hi_);
}

}  // namespace morphomap
