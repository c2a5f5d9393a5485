#pragma once
// The synthetic motion of fabric_frame_bench and of the determinism test: one AFS point per quad
// centre of a side x side cloth, pulled to the right so that, every frame, `cuts_per_frame` more
// columns of quad-to-quad links (side links each) open by half a cell, past the model's 1.25
// stretch threshold. About 2 % of the side per frame: 1 % of the cloth's 2 side (side - 1) links.

#include <algorithm>
#include <cmath>
#include <memory>

#include "morphomap/motion/afs.hpp"

namespace morphomap::bench {

inline constexpr float kCellSize = 0.1f;  // the model's grid.cell_size

struct PullPlan {
  unsigned side = 100;
  unsigned frames = 12;  // frames after the rest frame 0
  unsigned cuts_per_frame = 2;
  unsigned first_cut = 25;  // the first boundary, between columns first_cut and first_cut + 1

  static PullPlan for_side(unsigned side, unsigned frames) {
    PullPlan plan;
    plan.side = side;
    plan.frames = frames;
    plan.cuts_per_frame = std::max(1u, static_cast<unsigned>(std::lround(0.02 * side)));
    plan.first_cut = side / 4;
    return plan;
  }
  /// Links torn at every frame after the rest frame.
  std::size_t tears_per_frame() const { return std::size_t{cuts_per_frame} * side; }
  /// Quad-to-quad links of the whole cloth.
  std::size_t links() const { return 2 * std::size_t{side} * (side - 1); }
};

/// Frame f: the boundaries first_cut .. first_cut + f * cuts_per_frame - 1 are open; a column
/// right of k open boundaries is shifted by k half cells. The whole cloth also rises a little each
/// frame (no link changes length), so every vertex moves.
inline std::shared_ptr<const AnimationFunctionsSet> make_pull_motion(const PullPlan& plan) {
  MotionInfo info;
  info.points = plan.side * plan.side;
  info.frames = plan.frames + 1;
  info.dimension = 3;
  auto motion = std::make_shared<AnimationFunctionsSet>(info);
  for (unsigned f = 0; f <= plan.frames; ++f) {
    float* out = motion->mutable_frame(f).data();
    const long long open = static_cast<long long>(f) * plan.cuts_per_frame;
    for (unsigned y = 0; y < plan.side; ++y)
      for (unsigned x = 0; x < plan.side; ++x) {
        const long long shifted = std::clamp<long long>(
            static_cast<long long>(x) - static_cast<long long>(plan.first_cut), 0, open);
        float* p = out + 3 * (std::size_t{y} * plan.side + x);
        p[0] = (static_cast<float>(x) + 0.5f + 0.5f * static_cast<float>(shifted)) * kCellSize;
        p[1] = (static_cast<float>(y) + 0.5f) * kCellSize;
        p[2] = 0.01f * kCellSize * static_cast<float>(f);
      }
  }
  return motion;
}

}  // namespace morphomap::bench
