#include "morphomap/geometry/surface_fit.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {

// The vertex graph of the map, as compressed rows: the neighbours of vertex v across its edges
// are nbr[start[v] .. start[v + 1]).
struct VertexGraph {
  std::vector<std::uint32_t> start, nbr;
};

// Every edge of the map, or only those of its boundary faces (free for alpha_3).
VertexGraph vertex_graph(const GMap& m, std::size_t vertices, bool boundary_only) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (Dart d = 0; d < m.capacity(); ++d) {
    if (!m.is_alive(d) || (boundary_only && !m.is_free(3, d))) continue;
    const std::uint32_t a = m.cell_id(kVertex, d), b = m.cell_id(kVertex, m.alpha(0, d));
    if (a != b) edges.emplace_back(a, b);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  VertexGraph g;
  g.start.assign(vertices + 1, 0);
  for (const auto& e : edges) ++g.start[e.first + 1];
  for (std::size_t v = 0; v < vertices; ++v) g.start[v + 1] += g.start[v];
  g.nbr.reserve(edges.size());
  for (const auto& e : edges) g.nbr.push_back(e.second);
  return g;
}

// The eight vertices of each hexahedron, named by their place in it at rest: corner i has the
// x, y, z bits of i set when it lies above the hexahedron's centre on that axis (the voxels of a
// voxelizer are axis-aligned at rest). Volumes that are not such hexahedra are left out.
std::vector<std::uint32_t> hexahedra_of(const GMap& m, const std::vector<glm::dvec3>& rest) {
  std::vector<std::uint32_t> out;
  foreach_cell(m, kVolume, [&](Dart c) {
    std::array<std::uint32_t, 8> ids{};
    std::size_t count = 0;
    bool hexahedron = true;
    foreach_dart_of_cell(m, kVolume, c, [&](Dart d) {
      const std::uint32_t v = m.cell_id(kVertex, d);
      if (std::find(ids.begin(), ids.begin() + count, v) != ids.begin() + count) return;
      if (count == 8)
        hexahedron = false;
      else
        ids[count++] = v;
    });
    if (!hexahedron || count != 8) return;
    glm::dvec3 centre(0.0);
    for (const std::uint32_t v : ids) centre += rest[v] / 8.0;
    std::array<std::uint32_t, 8> named{};
    std::uint8_t seen = 0;
    for (const std::uint32_t v : ids) {
      const glm::dvec3 r = rest[v] - centre;
      const int k = (r.x > 0 ? 1 : 0) | (r.y > 0 ? 2 : 0) | (r.z > 0 ? 4 : 0);
      named[static_cast<std::size_t>(k)] = v;
      seen = static_cast<std::uint8_t>(seen | (1u << k));
    }
    if (seen == 0xff) out.insert(out.end(), named.begin(), named.end());
  });
  return out;
}

// The volume of hexahedron h as the six tetrahedra of the Kuhn split along its diagonal 0-7.
double hexahedron_volume(const std::vector<std::uint32_t>& hex, std::size_t h,
                         const std::vector<glm::dvec3>& p) {
  constexpr int kKuhn[6][3] = {{1, 3, 7}, {3, 2, 7}, {2, 6, 7}, {6, 4, 7}, {4, 5, 7}, {5, 1, 7}};
  const std::uint32_t* c = &hex[8 * h];
  const glm::dvec3 o = p[c[0]];
  double volume = 0.0;
  for (const auto& t : kKuhn)
    volume += glm::dot(p[c[t[0]]] - o, glm::cross(p[c[t[1]]] - o, p[c[t[2]]] - o));
  return volume / 6.0;
}

double mean_of_neighbours(const VertexGraph& g, const std::vector<glm::dvec3>& x, std::size_t v,
                          glm::dvec3& mean) {
  const std::uint32_t count = g.start[v + 1] - g.start[v];
  if (count == 0) return 0.0;
  glm::dvec3 sum(0.0);
  for (std::uint32_t j = g.start[v]; j < g.start[v + 1]; ++j) sum += x[g.nbr[j]];
  mean = sum / static_cast<double>(count);
  return count;
}

// Where the boundary vertices go: the closest points of the source, then steps that move each
// halfway to the mean of its neighbours along boundary edges and back onto the source. Closest
// points alone bunch the vertices of a staircase where the surface runs across its steps (both
// ends of a step's edge project near one point); the steps spread them out along the surface.
std::vector<glm::dvec3> boundary_targets(const std::vector<glm::dvec3>& rest,
                                         const std::vector<std::uint8_t>& boundary,
                                         const VertexGraph& surface, const TriangleLocator& source,
                                         unsigned iterations) {
  const std::size_t n = rest.size();
  std::vector<glm::dvec3> at = rest, next(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
    if (boundary[v]) at[v] = source.closest(rest[v]).point;
  });
  for (unsigned it = 0; it < iterations; ++it) {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
      next[v] = at[v];
      glm::dvec3 mean;
      if (boundary[v] && mean_of_neighbours(surface, at, v, mean) > 0.0)
        next[v] = source.closest(0.5 * (at[v] + mean)).point;
    });
    at.swap(next);
  }
  return at;
}

// The boundary's moves onto its targets, then Jacobi steps averaging the interior's moves.
std::vector<glm::dvec3> displacement(const std::vector<glm::dvec3>& rest,
                                     const std::vector<std::uint8_t>& boundary,
                                     const std::vector<glm::dvec3>& target, const VertexGraph& g,
                                     unsigned iterations) {
  const std::size_t n = rest.size();
  std::vector<glm::dvec3> move(n, glm::dvec3(0.0)), next(n);
  for (std::size_t v = 0; v < n; ++v)
    if (boundary[v]) move[v] = target[v] - rest[v];
  for (unsigned it = 0; it < iterations; ++it) {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
      next[v] = move[v];
      if (!boundary[v]) mean_of_neighbours(g, move, v, next[v]);
    });
    move.swap(next);
  }
  return move;
}

// Shortens the moves of the vertices of flattened hexahedra (halving, then cancelling) until
// none is; a hexahedron whose vertices stay at rest keeps its rest volume, so this ends.
std::size_t hold_back_folds(const std::vector<std::uint32_t>& hex,
                            const std::vector<glm::dvec3>& rest,
                            const std::vector<glm::dvec3>& move, const SurfaceFitOptions& options,
                            std::vector<glm::dvec3>& out) {
  const std::size_t n = rest.size(), hexahedra = hex.size() / 8;
  std::vector<double> rest_volume(hexahedra), scale(n, 1.0);
  std::vector<std::uint8_t> halvings(n, 0), folded(n, 0), ever(n, 0);
  for (std::size_t h = 0; h < hexahedra; ++h) rest_volume[h] = hexahedron_volume(hex, h, rest);
  for (bool again = true; again;) {
    for (std::size_t v = 0; v < n; ++v) out[v] = rest[v] + move[v] * scale[v];
    std::fill(folded.begin(), folded.end(), std::uint8_t{0});
    again = false;
    for (std::size_t h = 0; h < hexahedra; ++h) {
      if (hexahedron_volume(hex, h, out) >= options.min_volume_ratio * rest_volume[h]) continue;
      for (std::size_t k = 0; k < 8; ++k) folded[hex[8 * h + k]] = 1;
      again = true;
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (!folded[v] || scale[v] == 0.0) continue;
      ever[v] = 1;
      scale[v] = ++halvings[v] > options.backoff_steps ? 0.0 : scale[v] * 0.5;
    }
  }
  return static_cast<std::size_t>(std::count(ever.begin(), ever.end(), std::uint8_t{1}));
}

}  // namespace

SurfaceFitReport fit_to_surface(GMap& solid, const TriangleLocator& source,
                                const SurfaceFitOptions& options) {
  if (solid.dimension() != 3 || !solid.has_attribute(kVertex, kPositionAttribute))
    throw std::invalid_argument("fit_to_surface: needs a 3-map with vertex positions");
  auto& position = solid.attribute<glm::vec3>(kVertex, kPositionAttribute).column().values();
  const std::size_t n = position.size();
  std::vector<glm::dvec3> rest(position.begin(), position.end()), fitted(n);
  std::vector<std::uint8_t> boundary(n, 0);
  SurfaceFitReport report;
  for (Dart d = 0; d < solid.capacity(); ++d)
    if (solid.is_alive(d) && solid.is_free(3, d)) boundary[solid.cell_id(kVertex, d)] = 1;
  const std::vector<glm::dvec3> target = boundary_targets(
      rest, boundary, vertex_graph(solid, n, true), source, options.spread_iterations);
  const std::vector<glm::dvec3> move =
      displacement(rest, boundary, target, vertex_graph(solid, n, false), options.relax_iterations);
  report.held_back = hold_back_folds(hexahedra_of(solid, rest), rest, move, options, fitted);
  for (std::size_t v = 0; v < n; ++v) {
    position[v] = glm::vec3(fitted[v]);
    if (boundary[v]) {
      ++report.boundary_vertices;
      report.max_boundary_distance =
          std::max(report.max_boundary_distance, source.closest(fitted[v]).distance);
    } else if (fitted[v] != rest[v]) {
      ++report.relaxed_vertices;
    }
  }
  return report;
}

}  // namespace morphomap
