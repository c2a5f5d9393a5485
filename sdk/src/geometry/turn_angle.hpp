#pragma once
// The primitives' shared parametrisation of a circle.

#include <numbers>

namespace morphomap::geometry_detail {

/// The angle of step `i` of `n` around a full turn, in radians.
inline float turn_angle(unsigned i, unsigned n) {
  return 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(n);
}

}  // namespace morphomap::geometry_detail
