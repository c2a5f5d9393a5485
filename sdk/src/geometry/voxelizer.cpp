#include "morphomap/geometry/voxelizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <tbb/parallel_for.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "column_lookup.hpp"
#include "face_darts.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "triangle_voxelizer.hpp"

namespace morphomap {

namespace {

using geometry_detail::Triangle;

void check_closed(const GMap& surface, const std::string& what) {
  if (surface.dimension() != 2)
    throw VoxelizeError(what + ": voxelizing needs a surface (a 2-map), not a " +
                        std::to_string(surface.dimension()) + "-map");
  const auto& position = geometry_detail::require_positions<VoxelizeError>(surface, what);
  std::size_t open = 0;
  Dart first = kNoDart;
  for (Dart d = 0; d < surface.capacity(); ++d) {
    if (!surface.is_alive(d)) continue;
    if (surface.is_free(2, d) || surface.is_free(1, d) || surface.is_free(0, d)) {
      if (first == kNoDart) first = d;
      ++open;
    }
  }
  if (open == 0) return;
  const Dart other = surface.alpha(0, first);
  throw VoxelizeError(what + ": the surface is open (" + std::to_string(open) +
                      " darts lie on its boundary, e.g. the edge from " +
                      geometry_detail::describe_point(position[surface.cell_id(kVertex, first)]) +
                      " to " +
                      geometry_detail::describe_point(position[surface.cell_id(kVertex, other)]) +
                      "); an inside test needs a closed surface, every edge shared by two faces");
}

// Consistently oriented triangles (fans over the faces of the mesh extraction).
std::vector<Triangle> triangles_of(const GMap& surface) {
  MeshExtraction extraction(MeshExportOptions{false, false});
  extraction.rebuild(surface);
  const SurfaceMesh& mesh = extraction.mesh();
  std::vector<Triangle> out;
  auto point = [&](OpenMesh::VertexHandle v) {
    const auto& p = mesh.point(v);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  for (const auto f : mesh.faces()) {
    auto it = mesh.cfv_iter(f);
    const glm::dvec3 first = point(*it);
    ++it;
    glm::dvec3 previous = point(*it);
    for (++it; it.is_valid(); ++it) {
      const glm::dvec3 p = point(*it);
      out.push_back({first, previous, p});
      previous = p;
    }
  }
  return out;
}

// --- ray parity ----------------------------------------------------------------------------

// The 2D edge function of point p against the edge a -> b, computed from the canonically ordered
// endpoints so that the two triangles of a shared edge get exactly opposite values.
double edge_function(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  const bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
  const glm::dvec2& lo = swap ? b : a;
  const glm::dvec2& hi = swap ? a : b;
  const double w = (hi.x - lo.x) * (p.y - lo.y) - (hi.y - lo.y) * (p.x - lo.x);
  return swap ? -w : w;
}

// Of the two directions of an edge exactly one owns the points on it (a top-left rule).
bool owns_edge(const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 e = b - a;
  return e.y > 0.0 || (e.y == 0.0 && e.x < 0.0);
}

// Where the ray along +x through (p.y, p.z) crosses the triangle, if it does.
bool ray_hit(const Triangle& t, const glm::dvec2& p, double& x) {
  std::array<glm::dvec3, 3> v = t;
  auto yz = [](const glm::dvec3& q) { return glm::dvec2(q.y, q.z); };
  double area = edge_function(yz(v[0]), yz(v[1]), yz(v[2]));
  if (area == 0.0) return false;  // seen edge-on: the neighbouring triangles decide
  if (area < 0.0) {
    std::swap(v[1], v[2]);
    area = -area;
  }
  double w[3];
  for (int i = 0; i < 3; ++i) {
    const glm::dvec2 a = yz(v[(i + 1) % 3]), b = yz(v[(i + 2) % 3]);
    w[i] = edge_function(a, b, p);  // weight of vertex i
    if (w[i] < 0.0 || (w[i] == 0.0 && !owns_edge(a, b))) return false;
  }
  x = (w[0] * v[0].x + w[1] * v[1].x + w[2] * v[2].x) / (w[0] + w[1] + w[2]);
  return true;
}

void fill_by_ray_parity(const std::vector<Triangle>& triangles, VoxelGrid& grid) {
  const unsigned W = grid.width, H = grid.height, D = grid.depth;
  const double s = grid.voxel_size;
  const glm::dvec3 o(grid.origin);
  auto centre = [&](int axis, unsigned i) { return o[axis] + (static_cast<double>(i) + 0.5) * s; };
  struct Hit {
    std::uint32_t row;
    double x;
  };
  std::vector<Hit> hits;
  for (const Triangle& t : triangles) {
    const double y0 = std::min({t[0].y, t[1].y, t[2].y}), y1 = std::max({t[0].y, t[1].y, t[2].y});
    const double z0 = std::min({t[0].z, t[1].z, t[2].z}), z1 = std::max({t[0].z, t[1].z, t[2].z});
    // rows whose centre lies in the triangle's yz box (inclusive; the exact test decides)
    auto first = [&](double lo, double origin, unsigned n) {
      return static_cast<unsigned>(
          std::clamp(std::ceil((lo - origin) / s - 0.5), 0.0, static_cast<double>(n)));
    };
    auto last = [&](double hi, double origin, unsigned n) {
      return static_cast<long>(
          std::clamp(std::floor((hi - origin) / s - 0.5), -1.0, static_cast<double>(n) - 1.0));
    };
    const unsigned ja = first(y0, o.y, H), ka = first(z0, o.z, D);
    const long jb = last(y1, o.y, H), kb = last(z1, o.z, D);
    for (long k = ka; k <= kb; ++k)
      for (long j = ja; j <= jb; ++j) {
        double x;
        const glm::dvec2 p(centre(1, static_cast<unsigned>(j)),
                           centre(2, static_cast<unsigned>(k)));
        if (ray_hit(t, p, x)) hits.push_back({static_cast<std::uint32_t>(k * H + j), x});
      }
  }
  std::sort(hits.begin(), hits.end(),
            [](const Hit& a, const Hit& b) { return a.row != b.row ? a.row < b.row : a.x < b.x; });
  for (std::size_t h = 0; h < hits.size();) {
    std::size_t end = h;
    while (end < hits.size() && hits[end].row == hits[h].row) ++end;
    const std::uint32_t row = hits[h].row;
    std::size_t crossed = h;
    for (unsigned i = 0; i < W; ++i) {
      const double cx = centre(0, i);
      while (crossed < end && hits[crossed].x < cx) ++crossed;
      if ((crossed - h) % 2 == 1) grid.occupied[std::size_t{row} * W + i] = 1;
    }
    h = end;
  }
}

// --- winding number ----------------------------------------------------------------------------

double winding_number(const std::vector<Triangle>& triangles, const glm::dvec3& p) {
  double sum = 0.0;
  for (const Triangle& t : triangles) {
    const glm::dvec3 a = t[0] - p, b = t[1] - p, c = t[2] - p;
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double numerator = glm::dot(a, glm::cross(b, c));
    const double denominator =
        la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    sum += 2.0 * std::atan2(numerator, denominator);  // the solid angle of the triangle
  }
  return sum / (4.0 * std::numbers::pi);
}

void fill_by_winding_number(const std::vector<Triangle>& triangles, VoxelGrid& grid) {
  const unsigned W = grid.width, H = grid.height;
  const double s = grid.voxel_size;
  const glm::dvec3 o(grid.origin);
  tbb::parallel_for(0u, grid.depth, [&](unsigned k) {
    for (unsigned j = 0; j < H; ++j)
      for (unsigned i = 0; i < W; ++i) {
        const glm::dvec3 p = o + (glm::dvec3(i, j, k) + 0.5) * s;
        // the sign depends on the orientation, the magnitude is ~1 inside and ~0 outside
        if (std::abs(winding_number(triangles, p)) > 0.5)
          grid.occupied[(std::size_t{k} * H + j) * W + i] = 1;
      }
  });
}

// A ray through a hole of the soup, or along a crack between two of its triangles, sees one
// crossing too few and fills its row from there to the grid's end: a rod of voxels outside the
// solid. Rays along the three axes rarely all meet such a flaw at one voxel: each voxel takes the
// parity along x, y and z (a cyclic permutation of the coordinates turns y and z into x), and
// the generalized winding number where they disagree.
void fill_by_majority_of_axes(const std::vector<Triangle>& triangles, VoxelGrid& grid) {
  const std::size_t W = grid.width, H = grid.height, D = grid.depth;
  std::vector<std::uint8_t> votes(grid.occupied.size(), 0);
  std::vector<Triangle> turned(triangles.size());
  for (int shift = 0; shift < 3; ++shift) {
    auto turn = [shift](const glm::dvec3& p) {
      return glm::dvec3(p[shift], p[(shift + 1) % 3], p[(shift + 2) % 3]);
    };
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (std::size_t i = 0; i < 3; ++i) turned[t][i] = turn(triangles[t][i]);
    const std::size_t n[3] = {W, H, D};
    VoxelGrid axis;
    axis.width = static_cast<unsigned>(n[shift]);
    axis.height = static_cast<unsigned>(n[(shift + 1) % 3]);
    axis.depth = static_cast<unsigned>(n[(shift + 2) % 3]);
    axis.origin = glm::vec3(turn(glm::dvec3(grid.origin)));
    axis.voxel_size = grid.voxel_size;
    axis.occupied.assign(grid.occupied.size(), 0);
    fill_by_ray_parity(turned, axis);
    // voxel (i, j, k) of the turned grid is voxel c with c[shift] = i, c[shift + 1] = j, ...
    for (std::size_t k = 0; k < axis.depth; ++k)
      for (std::size_t j = 0; j < axis.height; ++j)
        for (std::size_t i = 0; i < axis.width; ++i) {
          std::size_t c[3];
          c[shift] = i, c[(shift + 1) % 3] = j, c[(shift + 2) % 3] = k;
          votes[(c[2] * H + c[1]) * W + c[0]] +=
              axis.occupied[(k * axis.height + j) * axis.width + i];
        }
  }
  // all three agree (the parity of one point does not depend on the ray's direction), or some ray
  // met a flaw: the winding number decides those few
  std::vector<std::size_t> split;
  for (std::size_t v = 0; v < votes.size(); ++v) {
    grid.occupied[v] = votes[v] >= 2 ? 1 : 0;
    if (votes[v] == 1 || votes[v] == 2) split.push_back(v);
  }
  const glm::dvec3 o(grid.origin);
  tbb::parallel_for(std::size_t{0}, split.size(), [&](std::size_t k) {
    const std::size_t v = split[k];
    const glm::dvec3 p =
        o + (glm::dvec3(double(v % W), double(v / W % H), double(v / (W * H))) + 0.5) *
                static_cast<double>(grid.voxel_size);
    grid.occupied[v] = std::abs(winding_number(triangles, p)) > 0.5 ? 1 : 0;
  });
}

}  // namespace

std::size_t VoxelGrid::count() const {
  return static_cast<std::size_t>(
      std::count_if(occupied.begin(), occupied.end(), [](std::uint8_t f) { return f != 0; }));
}

VoxelGrid voxelize_occupancy(const GMap& surface, const VoxelizeOptions& options,
                             const std::string& what) {
  check_closed(surface, what);
  return geometry_detail::voxelize_triangles(triangles_of(surface), options, what);
}

VoxelGrid geometry_detail::voxelize_triangles(const std::vector<Triangle>& triangles,
                                              const VoxelizeOptions& options,
                                              const std::string& what) {
  if (triangles.empty()) throw VoxelizeError(what + ": the surface has no face to voxelize");
  glm::dvec3 lo = triangles[0][0], hi = lo;
  for (const Triangle& t : triangles)
    for (const auto& p : t) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  const glm::dvec3 extent = hi - lo;
  const double longest = std::max({extent.x, extent.y, extent.z});
  if (!(longest > 0.0)) throw VoxelizeError(what + ": the surface's bounding box is a point");
  if (options.voxel_size <= 0.0f && options.resolution == 0)
    throw std::invalid_argument("voxelize: resolution must be at least 1 (or set voxel_size)");
  VoxelGrid grid;
  const double size = options.voxel_size > 0.0f ? options.voxel_size : longest / options.resolution;
  grid.voxel_size = static_cast<float>(size);
  std::array<unsigned, 3> n{};
  for (int axis = 0; axis < 3; ++axis) {
    // a side that is a whole number of voxels (up to rounding) gets exactly that many
    const double cells = std::ceil(extent[axis] / size - 1e-6);
    if (cells > 65535.0)
      throw std::invalid_argument("voxelize: more than 65535 voxels along one axis");
    n[static_cast<std::size_t>(axis)] = std::max(1u, static_cast<unsigned>(cells));
  }
  grid.width = n[0];
  grid.height = n[1];
  grid.depth = n[2];
  const glm::dvec3 span(n[0] * size, n[1] * size, n[2] * size);
  grid.origin = glm::vec3(lo - (span - extent) * 0.5);  // the grid is centred on the box
  grid.occupied.assign(std::size_t{n[0]} * n[1] * n[2], 0);
  if (options.test == InsideTest::ray_parity) {
    fill_by_majority_of_axes(triangles, grid);
  } else {
    fill_by_winding_number(triangles, grid);
  }
  if (options.largest_component_only) grid.keep_largest_component();
  return grid;
}

GMap voxelize_surface(const GMap& surface, const VoxelizeOptions& options,
                      const std::string& what) {
  return geometry_detail::hex_grid_of(voxelize_occupancy(surface, options, what), what);
}

GMap geometry_detail::hex_grid_of(VoxelGrid grid, const std::string& what) {
  if (grid.count() == 0)
    throw VoxelizeError(what + ": no voxel centre lies inside the surface at voxel size " +
                        std::to_string(grid.voxel_size) + "; use a finer resolution");
  HexGridOptions hex;
  hex.width = grid.width;
  hex.height = grid.height;
  hex.depth = grid.depth;
  hex.origin = grid.origin;
  hex.cell_size = glm::vec3(grid.voxel_size);
  hex.occupied = std::move(grid.occupied);
  // voxels touching only along an edge or at a corner: make_hex_grid gives every vertex orbit
  // there its own vertex cell, so the map is valid as built
  return make_hex_grid(hex);
}

GMap voxelize_mesh_file(const std::filesystem::path& file, const VoxelizeOptions& options,
                        const SurfaceBuildOptions& build) {
  return voxelize_surface(import_surface_mesh(file, build), options, file.string());
}

}  // namespace morphomap
