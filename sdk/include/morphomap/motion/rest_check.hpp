#pragma once
// Is this motion over this map? The checks that catch a mesh moved before its cache was exported,
// or a grid built at the origin for a cache centred on it: bounding boxes of the map at rest and
// of a motion frame, and the sentences that name them.

#include <algorithm>
#include <string>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace morphomap {

struct PositionBox {
  glm::dvec3 min{1e300}, max{-1e300};
  void add(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  glm::dvec3 centre() const { return 0.5 * (min + max); }
  glm::dvec3 size() const { return max - min; }
};

/// "(x, y, z)" with 4 significant digits.
std::string vector_text(const glm::dvec3& v);
/// "(min) .. (max)".
std::string box_text(const PositionBox& b);

/// Empty when the points' box lies over the map's: centres within `tolerance` times the map's
/// diagonal, and no side of the points' box more than that beyond the map's (the points may cover
/// less than the map: particles inside a cloth, quad centres). Otherwise the sentence that names
/// both boxes and how far apart their centres are.
std::string points_off_the_map(const PositionBox& map, const PositionBox& points, double tolerance);

}  // namespace morphomap
