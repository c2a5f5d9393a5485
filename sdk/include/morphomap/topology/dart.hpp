#pragma once
// Darts, involution masks and the cell vocabulary shared by the whole kernel.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace morphomap {

/// A dart is a 32-bit index into the map's arrays. Indices are stable until compact().
using Dart = std::uint32_t;
inline constexpr Dart kNoDart = std::numeric_limits<Dart>::max();

/// A set of involutions, bit i standing for alpha_i; orbits are traversed over such a set.
using OrbitMask = std::uint32_t;
inline constexpr unsigned kMaxDimension = 30;

constexpr OrbitMask alpha_bit(unsigned i) { return OrbitMask{1} << i; }
constexpr OrbitMask all_alphas(unsigned n) { return (OrbitMask{1} << (n + 1)) - 1; }

/// The involutions whose orbit is an i-cell of an n-map: every alpha but alpha_i.
/// cell_dimension == n + 1 means the connected component (every alpha).
constexpr OrbitMask cell_mask(unsigned n, unsigned cell_dimension) {
  return cell_dimension > n ? all_alphas(n) : all_alphas(n) & ~alpha_bit(cell_dimension);
}

/// Named cell dimensions, for readable call sites (`count_cells(m, kVertex)`).
inline constexpr unsigned kVertex = 0;
inline constexpr unsigned kEdge = 1;
inline constexpr unsigned kFace = 2;
inline constexpr unsigned kVolume = 3;

/// Raised by operations that would break a G-map rule; the message names the darts and the rule.
class TopologyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace morphomap
