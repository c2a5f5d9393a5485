#include "morphomap/geometry/soup_voxelizer.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "morphomap/geometry/mesh_import.hpp"
#include "triangle_voxelizer.hpp"

namespace morphomap {

namespace {

using geometry_detail::Triangle;

bool less_point(const glm::dvec3& a, const glm::dvec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// A triangle's identity up to rotation of its corners: the smallest corner first, so that the
// same triangle with the same orientation gives the same key, the reversed one another.
Triangle canonical_rotation(const Triangle& t) {
  std::size_t first = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (less_point(t[i], t[first])) first = i;
  return {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
}

bool less_triangle(const Triangle& a, const Triangle& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (less_point(a[i], b[i])) return true;
    if (less_point(b[i], a[i])) return false;
  }
  return false;
}

std::vector<Triangle> soup_triangles(const PolygonSoup& soup, SoupVoxelizeReport& report) {
  std::vector<Triangle> triangles;
  const std::size_t vertices = soup.positions.size();
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    if (face.size() < 3)
      throw VoxelizeError(soup.source + ": face " + std::to_string(f) + " has " +
                          std::to_string(face.size()) + " corners; a face needs at least 3");
    for (const std::uint32_t v : face)
      if (v >= vertices)
        throw VoxelizeError(soup.source + ": face " + std::to_string(f) + " refers to vertex " +
                            std::to_string(v) + " but the soup has " + std::to_string(vertices) +
                            " vertices");
    auto point = [&](std::size_t i) { return glm::dvec3(soup.positions[face[i]]); };
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      const Triangle t{point(0), point(i), point(i + 1)};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++report.degenerate;  // no area: no ray crosses it
        continue;
      }
      triangles.push_back(canonical_rotation(t));
    }
  }
  std::sort(triangles.begin(), triangles.end(), less_triangle);
  const auto end = std::unique(triangles.begin(), triangles.end());
  report.duplicates += static_cast<std::size_t>(triangles.end() - end);
  triangles.erase(end, triangles.end());
  report.triangles = triangles.size();
  return triangles;
}

}  // namespace

std::size_t VoxelGrid::keep_largest_component() {
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  const std::size_t W = width, H = height, D = depth, n = occupied.size();
  std::vector<std::uint32_t> label(n, kNone);
  std::vector<std::size_t> sizes, stack;
  for (std::size_t start = 0; start < n; ++start) {
    if (!occupied[start] || label[start] != kNone) continue;
    const auto id = static_cast<std::uint32_t>(sizes.size());
    std::size_t size = 0;
    label[start] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      ++size;
      const std::size_t x = v % W, y = v / W % H, z = v / (W * H);
      auto visit = [&](bool inside, std::size_t u) {
        if (inside && occupied[u] && label[u] == kNone) {
          label[u] = id;
          stack.push_back(u);
        }
      };
      visit(x > 0, v - 1);
      visit(x + 1 < W, v + 1);
      visit(y > 0, v - W);
      visit(y + 1 < H, v + W);
      visit(z > 0, v - W * H);
      visit(z + 1 < D, v + W * H);
    }
    sizes.push_back(size);
  }
  if (sizes.size() < 2) return 0;
  const auto largest =
      static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::size_t cleared = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (occupied[v] && label[v] != largest) {
      occupied[v] = 0;
      ++cleared;
    }
  return cleared;
}

VoxelGrid voxelize_soup_occupancy(const PolygonSoup& soup, const VoxelizeOptions& options,
                                  SoupVoxelizeReport* report) {
  SoupVoxelizeReport local;
  SoupVoxelizeReport& out = report ? *report : local;
  out = {};
  return geometry_detail::voxelize_triangles(soup_triangles(soup, out), options, soup.source);
}

GMap voxelize_soup(const PolygonSoup& soup, const VoxelizeOptions& options,
                   SoupVoxelizeReport* report) {
  return geometry_detail::hex_grid_of(voxelize_soup_occupancy(soup, options, report), soup.source);
}

GMap voxelize_soup_file(const std::filesystem::path& file, const VoxelizeOptions& options,
                        SoupVoxelizeReport* report) {
  PolygonSoup soup = read_polygon_soup(file);
  soup.source = file.string();
  return voxelize_soup(soup, options, report);
}

}  // namespace morphomap
