#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "morphomap/geometry/primitives.hpp"
#include "morphomap/topology/grid_builders.hpp"

#include "turn_angle.hpp"

namespace morphomap {

GMap make_box_volume(const BoxOptions& o) {
  if (o.width == 0 || o.height == 0 || o.depth == 0)
    throw std::invalid_argument("box: width, height and depth must be at least 1");
  if (!(o.size.x > 0.0f && o.size.y > 0.0f && o.size.z > 0.0f))
    throw std::invalid_argument("box: every side of size must be positive");
  HexGridOptions grid;
  grid.width = o.width;
  grid.height = o.height;
  grid.depth = o.depth;
  grid.origin = o.origin;
  grid.cell_size = o.size / glm::vec3(static_cast<float>(o.width), static_cast<float>(o.height),
                                      static_cast<float>(o.depth));
  return make_hex_grid(grid);
}

GMap make_bar_volume(const BarOptions& options) {
  return make_box_volume(bar_box(options));
}

PolyhedronSoup torus_polyhedra(const TorusOptions& o) {
  if (o.major_segments < 3) throw std::invalid_argument("torus: major_segments must be at least 3");
  if (o.cross_subdivisions < 1)
    throw std::invalid_argument("torus: cross_subdivisions must be at least 1");
  if (!(o.minor_radius > 0.0f && o.major_radius > o.minor_radius))
    throw std::invalid_argument("torus: need 0 < minor_radius < major_radius");
  const unsigned U = o.major_segments, S = o.cross_subdivisions, side = S + 1;
  PolyhedronSoup soup;
  soup.source = "torus volume";
  // slice u holds a side x side grid of points: a radially, b vertically
  for (unsigned u = 0; u < U; ++u) {
    const float theta = geometry_detail::turn_angle(u, U);
    for (unsigned b = 0; b < side; ++b)
      for (unsigned a = 0; a < side; ++a) {
        const float rho = o.major_radius - o.minor_radius +
                          2.0f * o.minor_radius * static_cast<float>(a) / static_cast<float>(S);
        const float z =
            -o.minor_radius + 2.0f * o.minor_radius * static_cast<float>(b) / static_cast<float>(S);
        soup.add_vertex(o.center + glm::vec3(rho * std::cos(theta), rho * std::sin(theta), z));
      }
  }
  auto id = [&](unsigned u, unsigned b, unsigned a) { return ((u % U) * side + b) * side + a; };
  for (unsigned u = 0; u < U; ++u)
    for (unsigned b = 0; b < S; ++b)
      for (unsigned a = 0; a < S; ++a) {
        std::array<std::uint32_t, 8> c;
        for (unsigned k = 0; k < 8; ++k)
          c[k] = id(u + ((k >> 2) & 1), b + ((k >> 1) & 1), a + (k & 1));
        soup.add_hexahedron(c);
      }
  return soup;
}

GMap make_torus_volume(const TorusOptions& options) {
  return make_volume_from_polyhedra(torus_polyhedra(options));
}

PolyhedronSoup cone_polyhedra(const ConeOptions& o) {
  if (o.segments < 3) throw std::invalid_argument("cone: segments must be at least 3");
  if (o.rings < 1) throw std::invalid_argument("cone: rings must be at least 1");
  if (!(o.radius > 0.0f && o.height > 0.0f))
    throw std::invalid_argument("cone: radius and height must be positive");
  const unsigned S = o.segments, R = o.rings;
  PolyhedronSoup soup;
  soup.source = "cone volume";
  // per level r < R: an axis point, then S rim points; the apex last
  for (unsigned r = 0; r < R; ++r) {
    const float t = static_cast<float>(r) / static_cast<float>(R);
    soup.add_vertex(o.base_center + glm::vec3(0.0f, 0.0f, o.height * t));
    for (unsigned j = 0; j < S; ++j) {
      const float a = geometry_detail::turn_angle(j, S);
      soup.add_vertex(o.base_center + glm::vec3(o.radius * (1.0f - t) * std::cos(a),
                                                o.radius * (1.0f - t) * std::sin(a), o.height * t));
    }
  }
  const std::uint32_t apex = soup.add_vertex(o.base_center + glm::vec3(0.0f, 0.0f, o.height));
  auto axis = [&](unsigned r) { return r * (S + 1); };
  auto rim = [&](unsigned r, unsigned j) { return r * (S + 1) + 1 + j % S; };
  for (unsigned r = 0; r < R; ++r)
    for (unsigned j = 0; j < S; ++j) {
      if (r + 1 < R) {
        soup.add_prism(
            {axis(r), rim(r, j), rim(r, j + 1), axis(r + 1), rim(r + 1, j), rim(r + 1, j + 1)});
      } else {
        soup.add_tetrahedron({axis(r), rim(r, j), rim(r, j + 1), apex});
      }
    }
  return soup;
}

GMap make_cone_volume(const ConeOptions& options) {
  return make_volume_from_polyhedra(cone_polyhedra(options));
}

}  // namespace morphomap
