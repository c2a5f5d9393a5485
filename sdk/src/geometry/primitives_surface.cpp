#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphomap/geometry/primitives.hpp"

#include "turn_angle.hpp"

namespace morphomap {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

PolygonSoup box_polygons(const BoxOptions& o) {
  require(o.width > 0 && o.height > 0 && o.depth > 0,
          "box: width, height and depth must be at least 1");
  require(o.size.x > 0.0f && o.size.y > 0.0f && o.size.z > 0.0f,
          "box: every side of size must be positive");
  const std::array<std::uint64_t, 3> n{o.width, o.height, o.depth};
  // lattice point (i, j, k) as one key; i varies fastest
  auto key = [&](const std::array<std::uint64_t, 3>& l) {
    return l[0] + (n[0] + 1) * (l[1] + (n[1] + 1) * l[2]);
  };
  // the corners of every surface quad, counter-clockwise seen from outside
  std::vector<std::uint64_t> corners;
  corners.reserve(8 * (n[0] * n[1] + n[1] * n[2] + n[0] * n[2]));
  for (unsigned a = 0; a < 3; ++a) {
    const unsigned u = (a + 1) % 3, v = (a + 2) % 3;  // u x v points along +a
    for (unsigned side = 0; side < 2; ++side)
      for (std::uint64_t j = 0; j < n[v]; ++j)
        for (std::uint64_t i = 0; i < n[u]; ++i) {
          const unsigned du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (unsigned c = 0; c < 4; ++c) {
            const unsigned cc = side ? c : 3 - c;
            std::array<std::uint64_t, 3> l{};
            l[a] = side * n[a];
            l[u] = i + du[cc];
            l[v] = j + dv[cc];
            corners.push_back(key(l));
          }
        }
  }
  // one soup vertex per distinct surface point: sorting the keys costs the surface, not the
  // volume, of the lattice
  std::vector<std::uint64_t> points(corners);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  PolygonSoup soup;
  soup.source = "box";
  soup.positions.reserve(points.size());
  for (const std::uint64_t p : points) {
    const std::uint64_t i = p % (n[0] + 1), j = (p / (n[0] + 1)) % (n[1] + 1),
                        k = p / ((n[0] + 1) * (n[1] + 1));
    const glm::vec3 t(static_cast<float>(i) / static_cast<float>(n[0]),
                      static_cast<float>(j) / static_cast<float>(n[1]),
                      static_cast<float>(k) / static_cast<float>(n[2]));
    soup.add_vertex(o.origin + t * o.size);
  }
  soup.face_vertices.reserve(corners.size());
  soup.face_offsets.reserve(corners.size() / 4 + 1);
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const auto it = std::lower_bound(points.begin(), points.end(), corners[c]);
    soup.face_vertices.push_back(static_cast<std::uint32_t>(it - points.begin()));
    if (c % 4 == 3)
      soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
  }
  return soup;
}

GMap make_box_surface(const BoxOptions& options) {
  return make_surface_from_polygons(box_polygons(options));
}

BoxOptions bar_box(const BarOptions& o) {
  require(o.length > 0.0f && o.thickness > 0.0f, "bar: length and thickness must be positive");
  require(o.segments > 0 && o.cross_subdivisions > 0,
          "bar: segments and cross_subdivisions must be at least 1");
  BoxOptions box;
  box.width = o.segments;
  box.height = box.depth = o.cross_subdivisions;
  box.size = glm::vec3(o.length, o.thickness, o.thickness);
  box.origin = o.origin - glm::vec3(0.0f, 0.5f * o.thickness, 0.5f * o.thickness);
  return box;
}

GMap make_bar_surface(const BarOptions& options) {
  return make_box_surface(bar_box(options));
}

PolygonSoup torus_polygons(const TorusOptions& o) {
  require(o.major_segments >= 3 && o.minor_segments >= 3,
          "torus: major_segments and minor_segments must be at least 3 (fewer would join a quad to "
          "itself)");
  require(o.minor_radius > 0.0f && o.major_radius > o.minor_radius,
          "torus: need 0 < minor_radius < major_radius");
  const unsigned U = o.major_segments, V = o.minor_segments;
  PolygonSoup soup;
  soup.source = "torus";
  for (unsigned i = 0; i < U; ++i)
    for (unsigned j = 0; j < V; ++j) {
      const float theta = geometry_detail::turn_angle(i, U),
                  phi = geometry_detail::turn_angle(j, V);
      const float ring = o.major_radius + o.minor_radius * std::cos(phi);
      soup.add_vertex(o.center + glm::vec3(ring * std::cos(theta), ring * std::sin(theta),
                                           o.minor_radius * std::sin(phi)));
    }
  auto id = [&](unsigned i, unsigned j) { return (i % U) * V + j % V; };
  // periodic in both directions: the last row and column wrap to the first
  for (unsigned i = 0; i < U; ++i)
    for (unsigned j = 0; j < V; ++j)
      soup.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return soup;
}

GMap make_torus_surface(const TorusOptions& options) {
  return make_surface_from_polygons(torus_polygons(options));
}

PolygonSoup cone_polygons(const ConeOptions& o) {
  require(o.segments >= 3, "cone: segments must be at least 3");
  require(o.rings >= 1, "cone: rings must be at least 1");
  require(o.radius > 0.0f && o.height > 0.0f, "cone: radius and height must be positive");
  const unsigned S = o.segments, R = o.rings;
  PolygonSoup soup;
  soup.source = "cone";
  // circle r (0 = base) of S vertices at height r h / R, then the apex and the base centre
  for (unsigned r = 0; r < R; ++r) {
    const float t = static_cast<float>(r) / static_cast<float>(R);
    for (unsigned j = 0; j < S; ++j) {
      const float a = geometry_detail::turn_angle(j, S);
      soup.add_vertex(o.base_center + glm::vec3(o.radius * (1.0f - t) * std::cos(a),
                                                o.radius * (1.0f - t) * std::sin(a), o.height * t));
    }
  }
  const std::uint32_t apex = soup.add_vertex(o.base_center + glm::vec3(0.0f, 0.0f, o.height));
  const std::uint32_t centre = soup.add_vertex(o.base_center);
  auto id = [&](unsigned r, unsigned j) { return r * S + j % S; };
  for (unsigned r = 0; r + 1 < R; ++r)
    for (unsigned j = 0; j < S; ++j)
      soup.add_face({id(r, j), id(r, j + 1), id(r + 1, j + 1), id(r + 1, j)});
  for (unsigned j = 0; j < S; ++j) soup.add_face({id(R - 1, j), id(R - 1, j + 1), apex});
  for (unsigned j = 0; j < S; ++j) soup.add_face({centre, id(0, j + 1), id(0, j)});
  return soup;
}

GMap make_cone_surface(const ConeOptions& options) {
  return make_surface_from_polygons(cone_polygons(options));
}

}  // namespace morphomap
