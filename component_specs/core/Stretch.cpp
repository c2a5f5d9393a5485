#include "Stretch.generated.hpp"

#include <algorithm>

namespace morphomap_pack_core {

class Stretch final : public StretchBase {
 public:
  // The members cache the candidate pairs derived from the clusters (rebuilt when their revision
  // changes): a fresh instance derives the same pairs and senses the same.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  // No copy of the stretch history: it is the motion itself, read back over the window, so it is
  // never stale when the candidates change or the run skips frames
  // (docs/design/0012-sensor-windows-and-vtk-series.md).
  morphomap::ClusterCandidatePairs candidates_;  // derived from the clusters when none given
  std::vector<morphomap::FrameView> window_;     // the last k motion frames, newest first
};

void Stretch::execute(const Params& param, const Inlets& in, Outlets& out) {
  const PointPairs& candidates = candidates_.choose(clusters(), in.candidates);
  const RestAndCurrentFrames sensed = rest_and_current_frames(motion(), frame(), param.rest_frame);
  const FrameView& now = sensed.now;
  const FrameView& rest = sensed.rest;
  const std::uint32_t n = now.size();
  out.pairs.clear();
  out.max_stretch = 0.0;
  const auto k = static_cast<long long>(param.frames);
  // the window is motion frames current - k + 1 .. current; before it is full nothing fires
  const bool window_full = frame().current - k + 1 >= 0;
  window_.clear();
  if (window_full)
    for (long long f = frame().current; f > frame().current - k; --f)
      window_.push_back(motion().frame(static_cast<std::uint32_t>(f)));
  const auto threshold = static_cast<float>(param.threshold);
  double largest = 0.0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    // not a structured binding: the lambda below captures a and b
    const std::uint32_t a = candidates[i].a, b = candidates[i].b;
    check_pair_in_motion(candidates[i], n);
    const float r = param.relative ? glm::distance(rest[a], rest[b]) : 1.0f;
    const auto stretch = [&](const FrameView& at) {
      const float d = glm::distance(at[a], at[b]);
      return param.relative ? (r > 0.0f ? d / r : 0.0f) : d;
    };
    const float current = stretch(now);
    largest = std::max(largest, static_cast<double>(current));
    if (!window_full || !(current > threshold)) continue;
    // newest first: most pairs fail on the current frame, so the window costs one distance each
    bool sustained = true;
    for (std::size_t w = 1; w < window_.size() && sustained; ++w)
      sustained = stretch(window_[w]) > threshold;
    if (sustained) out.pairs.push_back(candidates[i]);
  }
  out.max_stretch = largest;
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Stretch)
