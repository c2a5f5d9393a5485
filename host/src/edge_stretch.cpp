#include "edge_stretch.hpp"

#include <algorithm>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "morphomap/geometry/mesh_import.hpp"

namespace morphomap::host {

namespace {

/// The mesh's edges, each once, as vertex pairs (a < b).
std::vector<std::pair<std::uint32_t, std::uint32_t>> mesh_edges(const PolygonSoup& soup) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

EdgeStretch edge_stretch(const MotionSource& motion, const std::filesystem::path& mesh) {
  const PolygonSoup soup = read_polygon_soup(mesh);
  EdgeStretch s;
  s.vertices = soup.positions.size();
  if (motion.points() != s.vertices)
    throw std::runtime_error("the motion has " + std::to_string(motion.points()) +
                             " points per frame and " + mesh.string() + " " +
                             std::to_string(s.vertices) +
                             " vertices: a cache of this mesh has one point per vertex");
  const auto edges = mesh_edges(soup);
  s.edges = edges.size();
  if (motion.frames() == 0 || edges.empty()) return s;
  std::vector<double> rest(edges.size()), ratio(edges.size());
  const FrameView first = motion.frame(0);
  for (std::size_t e = 0; e < edges.size(); ++e)
    rest[e] = glm::distance(glm::dvec3(first[edges[e].first]), glm::dvec3(first[edges[e].second]));
  const std::size_t p99 = (edges.size() - 1) * 99 / 100;
  for (std::uint32_t f = 0; f < motion.frames(); ++f) {
    const FrameView now = motion.frame(f);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double d =
          glm::distance(glm::dvec3(now[edges[e].first]), glm::dvec3(now[edges[e].second]));
      ratio[e] = rest[e] > 0.0 ? d / rest[e] : 1.0;
    }
    const double largest = *std::max_element(ratio.begin(), ratio.end());
    std::nth_element(ratio.begin(), ratio.begin() + static_cast<std::ptrdiff_t>(p99), ratio.end());
    s.per_frame.emplace_back(largest, ratio[p99]);
    if (largest > s.per_frame[s.peak_frame].first) s.peak_frame = f;
  }
  s.suggested_min = s.per_frame[s.peak_frame].second;
  s.suggested_max = s.per_frame[s.peak_frame].first;
  return s;
}

}  // namespace morphomap::host
