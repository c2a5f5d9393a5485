#include "morphomap/clusters/vertex_zones.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {
constexpr std::size_t kZoneGrain = 1024;  // vertices per task
}

void point_displacements(const FrameView& now, const FrameView& rest,
                         std::vector<glm::dvec3>& displacement) {
  const std::uint32_t n = std::min(now.size(), rest.size());
  displacement.resize(n);
  for (std::uint32_t p = 0; p < n; ++p) displacement[p] = glm::dvec3(now[p]) - glm::dvec3(rest[p]);
}

void blend_cluster_average(const VertexZones& zones, const Clusters& clusters,
                           std::span<const glm::dvec3> point_displacement,
                           std::span<const glm::vec3> rest, std::span<glm::vec3> position,
                           std::vector<glm::dvec3>& cluster_displacement) {
  const std::size_t n = point_displacement.size();
  cluster_displacement.assign(clusters.size(), glm::dvec3(0.0));
  std::vector<std::uint8_t> has(clusters.size(), 0);
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    glm::dvec3 sum(0.0);
    std::size_t count = 0;
    for (const std::uint32_t p : clusters.points(k))
      if (p < n) {
        sum += point_displacement[p];
        ++count;
      }
    // one point: its displacement as it is, so equal displacements stay bit-equal
    if (count == 1) cluster_displacement[k] = sum;
    if (count > 1) cluster_displacement[k] = sum / static_cast<double>(count);
    has[k] = count > 0;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, zones.vertex_count(), kZoneGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const std::uint32_t vc = zones.vertex(i);
                        const auto ks = zones.clusters(i);
                        const auto ws = zones.weights(i);
                        std::size_t anchor = ks.size();
                        for (std::size_t j = 0; j < ks.size(); ++j)
                          if (has[ks[j]] && (anchor == ks.size() || ws[j] > ws[anchor])) anchor = j;
                        if (anchor == ks.size()) {
                          position[vc] = rest[vc];
                          continue;
                        }
                        const glm::dvec3 a = cluster_displacement[ks[anchor]];
                        glm::dvec3 sum(0.0);
                        double total = 0.0;
                        for (std::size_t j = 0; j < ks.size(); ++j) {
                          if (!has[ks[j]]) continue;
                          sum += static_cast<double>(ws[j]) * (cluster_displacement[ks[j]] - a);
                          total += ws[j];
                        }
                        position[vc] = glm::vec3(glm::dvec3(rest[vc]) + a + sum / total);
                      }
                    });
}

void blend_inverse_distance(const VertexZones& zones, const Clusters& clusters,
                            std::span<const glm::dvec3> point_displacement,
                            const FrameView& rest_points, double power,
                            std::span<const glm::vec3> rest, std::span<glm::vec3> position) {
  const std::size_t n = point_displacement.size();
  const double half_power = 0.5 * power;
  // d^power from d^2; the usual powers without pow(), which dominates the blend otherwise
  const auto distance_power = [power, half_power](double d2) {
    if (power == 2.0) return d2;
    if (power == 1.0) return std::sqrt(d2);
    if (power == 4.0) return d2 * d2;
    return std::pow(d2, half_power);
  };
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, zones.vertex_count(), kZoneGrain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const std::uint32_t vc = zones.vertex(i);
          const glm::dvec3 x(rest[vc]);
          const auto ks = zones.clusters(i);
          const auto ws = zones.weights(i);
          // pass 1: the heaviest point (the anchor), or a point sitting on the vertex
          double heaviest = -1.0;
          std::uint32_t anchor = 0;
          bool exact = false;
          for (std::size_t j = 0; j < ks.size() && !exact; ++j)
            for (const std::uint32_t p : clusters.points(ks[j])) {
              if (p >= n) continue;
              const glm::dvec3 e = glm::dvec3(rest_points[p]) - x;
              const double d2 = e.x * e.x + e.y * e.y + e.z * e.z;
              if (d2 == 0.0) {
                anchor = p;
                exact = true;
                break;
              }
              const double w = ws[j] / distance_power(d2);
              if (w > heaviest || (w == heaviest && p < anchor)) {
                heaviest = w;
                anchor = p;
              }
            }
          if (!exact && heaviest < 0.0) {
            position[vc] = rest[vc];
            continue;
          }
          const glm::dvec3 a = point_displacement[anchor];
          glm::dvec3 sum(0.0);
          double total = 0.0;
          if (!exact)
            for (std::size_t j = 0; j < ks.size(); ++j)
              for (const std::uint32_t p : clusters.points(ks[j])) {
                if (p >= n) continue;
                const glm::dvec3 e = glm::dvec3(rest_points[p]) - x;
                const double w = ws[j] / distance_power(e.x * e.x + e.y * e.y + e.z * e.z);
                sum += w * (point_displacement[p] - a);
                total += w;
              }
          position[vc] =
              glm::vec3(glm::dvec3(rest[vc]) + a + (total > 0.0 ? sum / total : glm::dvec3(0.0)));
        }
      });
}

}  // namespace morphomap
