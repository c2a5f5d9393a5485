#pragma once
// `morphomap motion info CACHE --mesh MESH`: how much a point cache stretches the edges of the
// mesh it was made for (point i is the mesh's vertex i), per frame, and the range of relative
// sensing thresholds that tear some of them — so a threshold is picked from data, not by a sweep.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "morphomap/motion/point_cache.hpp"

namespace morphomap::host {

struct EdgeStretch {
  std::size_t vertices = 0, edges = 0;
  /// Per frame: the largest and the 99th-percentile length over length at frame 0.
  std::vector<std::pair<double, double>> per_frame;
  /// The frame with the largest stretch, and the suggested range of core.PairDistance's relative
  /// threshold: from the 99th percentile there (about 1 % of the edges tear by then) to the
  /// largest (nothing tears above it).
  std::uint32_t peak_frame = 0;
  double suggested_min = 1.0, suggested_max = 1.0;
};

/// Throws std::runtime_error naming both counts when the cache has not one point per vertex.
EdgeStretch edge_stretch(const MotionSource& motion, const std::filesystem::path& mesh);

}  // namespace morphomap::host
