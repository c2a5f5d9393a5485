#include "RelativeVelocity.generated.hpp"

#include <algorithm>
#include <cmath>

namespace morphomap_pack_core {

class RelativeVelocity final : public RelativeVelocityBase {
 public:
  // The members cache the candidate pairs derived from the clusters (rebuilt when their revision
  // changes): a fresh instance derives the same pairs and senses the same.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::ClusterCandidatePairs candidates_;  // derived from the clusters when none given
};

void RelativeVelocity::execute(const Params& param, const Inlets& in, Outlets& out) {
  const bool separation = param.measure == Measure::separation;
  const PointPairs& candidates = candidates_.choose(clusters(), in.candidates);
  const auto frames = static_cast<long long>(motion().frames());
  if (frame().current < 0 || frame().current >= frames)
    throw ComponentError("frame " + std::to_string(frame().current) + " must be in the motion (" +
                         std::to_string(frames) + " frames)");
  out.pairs.clear();
  out.max_speed = 0.0;
  // the motion's first frame has no frame before it: nothing moves yet
  if (frame().current == 0) return;
  const FrameView now = motion().frame(static_cast<std::uint32_t>(frame().current));
  const FrameView before = motion().frame(static_cast<std::uint32_t>(frame().current - 1));
  const std::uint32_t n = now.size();
  // a velocity in length units per second of the motion, whatever the run's frame step
  const double rate = motion().info().frame_rate;
  double largest = 0.0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto [a, b] = candidates[i];
    check_pair_in_motion(candidates[i], n);
    const glm::dvec3 gap_now = glm::dvec3(now[b]) - glm::dvec3(now[a]);
    const glm::dvec3 gap_before = glm::dvec3(before[b]) - glm::dvec3(before[a]);
    const double speed = separation ? (glm::length(gap_now) - glm::length(gap_before)) * rate
                                    : glm::length(gap_now - gap_before) * rate;
    double value = speed;
    if (param.relative) {
      const double rest = glm::length(gap_before);
      value = rest > 0.0 ? speed / rest : 0.0;
    }
    largest = std::max(largest, value);
    if (value > param.threshold) out.pairs.push_back(candidates[i]);
  }
  out.max_speed = largest;
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::RelativeVelocity)
