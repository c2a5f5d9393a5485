#include "morphomap/motion/rest_check.hpp"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace morphomap {

std::string vector_text(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
  return buf;
}

std::string box_text(const PositionBox& b) {
  return vector_text(b.min) + " .. " + vector_text(b.max);
}

std::string points_off_the_map(const PositionBox& map, const PositionBox& points,
                               double tolerance) {
  const double diagonal = std::max(glm::length(map.size()), 1e-12);
  const double allowed = tolerance * diagonal;
  const glm::dvec3 centres = points.centre() - map.centre();
  const glm::dvec3 beyond = glm::max(map.min - points.min, points.max - map.max);
  const double out = std::max({beyond.x, beyond.y, beyond.z});
  if (glm::length(centres) <= allowed && out <= allowed) return {};
  char share[64];
  std::snprintf(share, sizeof share, "%.1f %%", 100.0 * glm::length(centres) / diagonal);
  return "map box " + box_text(map) + ", points' box " + box_text(points) + "; centres apart by " +
         vector_text(centres) + " (" + share + " of the map's diagonal)";
}

}  // namespace morphomap
