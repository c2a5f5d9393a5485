#include "morphomap/geometry/palette.hpp"

#include <cmath>

namespace morphomap {

glm::vec3 palette_color(std::uint32_t i) {
  // Hues a golden-ratio turn apart never repeat and stay distinct for neighbouring indices.
  const double hue = std::fmod(0.08 + 0.618033988749895 * static_cast<double>(i), 1.0) * 6.0;
  const double s = 0.55, v = 0.9;
  const double c = v * s, x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  return {static_cast<float>(r + m), static_cast<float>(g + m), static_cast<float>(b + m)};
}

}  // namespace morphomap
