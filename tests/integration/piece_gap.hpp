#pragma once
// How far apart the pieces of an exported frame are, measured on the file alone (an oracle that
// knows nothing of the G-map or the animator): the faces split into connected components (faces
// sharing a vertex index), and the distance between the closest vertices of the two largest
// (most faces), relative to the diagonal of the bounding box of every vertex a face uses. A crack
// that does not open leaves its lips on top of each other: a gap of zero.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::test {

struct PieceGap {
  std::size_t pieces = 0;  // connected components with at least one face
  double gap = 0.0;        // between the two largest; 0 with fewer than two pieces
  double diagonal = 0.0;
  double relative() const { return diagonal > 0.0 ? gap / diagonal : 0.0; }
};

inline PieceGap two_largest_pieces_gap(const PolygonSoup& soup) {
  const std::size_t n = soup.positions.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> used(n, 0);
  const std::size_t faces = soup.face_offsets.size() - 1;
  for (std::size_t f = 0; f < faces; ++f) {
    const std::uint32_t first = soup.face_vertices[soup.face_offsets[f]];
    for (std::uint32_t c = soup.face_offsets[f]; c < soup.face_offsets[f + 1]; ++c) {
      used[soup.face_vertices[c]] = 1;
      parent[root(soup.face_vertices[c])] = root(first);
    }
  }
  std::vector<std::size_t> faces_of(n, 0);
  for (std::size_t f = 0; f < faces; ++f)
    ++faces_of[root(soup.face_vertices[soup.face_offsets[f]])];
  std::vector<std::uint32_t> roots;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::uint32_t v = 0; v < n; ++v) {
    if (faces_of[v] > 0) roots.push_back(v);
    if (used[v]) {
      lo = glm::min(lo, glm::dvec3(soup.positions[v]));
      hi = glm::max(hi, glm::dvec3(soup.positions[v]));
    }
  }
  PieceGap result;
  result.pieces = roots.size();
  if (result.pieces > 0) result.diagonal = glm::distance(lo, hi);
  if (result.pieces < 2) return result;
  std::partial_sort(roots.begin(), roots.begin() + 2, roots.end(),
                    [&](std::uint32_t a, std::uint32_t b) { return faces_of[a] > faces_of[b]; });
  std::vector<glm::dvec3> a, b;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!used[v]) continue;
    if (root(v) == roots[0]) a.emplace_back(soup.positions[v]);
    if (root(v) == roots[1]) b.emplace_back(soup.positions[v]);
  }
  double closest = std::numeric_limits<double>::max();
  for (const auto& p : a)
    for (const auto& q : b) closest = std::min(closest, glm::distance(p, q));
  result.gap = closest;
  return result;
}

}  // namespace morphomap::test
