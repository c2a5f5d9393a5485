#include "face_darts.hpp"

#include <algorithm>
#include <cstdio>

namespace morphomap::geometry_detail {

std::string describe_point(const glm::vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.7g, %.7g, %.7g)", static_cast<double>(p.x),
                static_cast<double>(p.y), static_cast<double>(p.z));
  return buffer;
}

std::uint32_t face_of_corner(std::span<const std::uint32_t> face_offsets, std::uint32_t corner) {
  const auto it = std::upper_bound(face_offsets.begin(), face_offsets.end(), corner);
  return static_cast<std::uint32_t>(it - face_offsets.begin() - 1);
}

void link_face_cycles(GMap& map, std::span<const std::uint32_t> face_offsets) {
  auto a0 = map.alpha_array_for_building(0);
  auto a1 = map.alpha_array_for_building(1);
  for (std::size_t f = 0; f + 1 < face_offsets.size(); ++f) {
    const std::uint32_t first = face_offsets[f], k = face_offsets[f + 1] - first;
    for (std::uint32_t j = 0; j < k; ++j) {
      const Dart d = 2 * (first + j);
      const Dart next = 2 * (first + (j + 1) % k);
      a0[d] = d + 1;
      a0[d + 1] = d;
      a1[d + 1] = next;
      a1[next] = d + 1;
    }
  }
}

std::vector<std::uint32_t> dart_vertices(std::span<const std::uint32_t> face_offsets,
                                         std::span<const std::uint32_t> face_vertices) {
  std::vector<std::uint32_t> out(2 * face_vertices.size());
  for (std::size_t f = 0; f + 1 < face_offsets.size(); ++f) {
    const std::uint32_t first = face_offsets[f], k = face_offsets[f + 1] - first;
    for (std::uint32_t j = 0; j < k; ++j) {
      out[2 * (first + j)] = face_vertices[first + j];
      out[2 * (first + j) + 1] = face_vertices[first + (j + 1) % k];
    }
  }
  return out;
}

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  const auto lo = std::min(a, b), hi = std::max(a, b);
  return (std::uint64_t{lo} << 32) | hi;
}

bool link_sides(std::span<Dart> alpha, std::span<const std::uint32_t> dart_vertex, std::uint32_t c1,
                std::uint32_t c2) {
  const Dart d = 2 * c1, e = 2 * c2;
  const bool same_way = dart_vertex[d] == dart_vertex[e];
  const Dart e_at_d = same_way ? e : e + 1;  // the dart of side 2 at d's vertex
  const Dart e_other = same_way ? e + 1 : e;
  alpha[d] = e_at_d;
  alpha[e_at_d] = d;
  alpha[d + 1] = e_other;
  alpha[e_other] = d + 1;
  return same_way;
}

std::uint32_t number_orbits(const GMap& map, OrbitMask mask, std::vector<std::uint32_t>& cell_of) {
  // A plain depth-first walk using cell_of itself as the visited mark: builders number every dart
  // of a fresh map, so no marker (and no per-orbit allocation) is needed.
  const std::size_t n = map.capacity();
  cell_of.assign(n, kUnassigned);
  std::vector<Dart> stack;
  std::uint32_t next = 0;
  const unsigned dim = map.dimension();
  for (Dart start = 0; start < n; ++start) {
    if (cell_of[start] != kUnassigned) continue;
    cell_of[start] = next;
    stack.push_back(start);
    while (!stack.empty()) {
      const Dart x = stack.back();
      stack.pop_back();
      for (unsigned i = 0; i <= dim; ++i) {
        if (!(mask & alpha_bit(i))) continue;
        const Dart y = map.alpha(i, x);
        if (cell_of[y] == kUnassigned) {
          cell_of[y] = next;
          stack.push_back(y);
        }
      }
    }
    ++next;
  }
  return next;
}

std::uint32_t find_split_vertex(std::span<const std::uint32_t> dart_vertex,
                                std::span<const std::uint32_t> cell_of, std::size_t vertex_count) {
  std::vector<std::uint32_t> first_cell(vertex_count, kUnassigned);
  for (std::size_t d = 0; d < dart_vertex.size(); ++d) {
    auto& seen = first_cell[dart_vertex[d]];
    if (seen == kUnassigned) {
      seen = cell_of[d];
    } else if (seen != cell_of[d]) {
      return dart_vertex[d];
    }
  }
  return kUnassigned;
}

}  // namespace morphomap::geometry_detail
