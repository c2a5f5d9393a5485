#include "PairDistance.generated.hpp"

#include "morphomap/clusters/pair_stretch.hpp"

namespace morphomap_pack_core {

class PairDistance final : public PairDistanceBase {
 public:
  // The scratch and the candidate pairs (a cache keyed by the clusters revision): a fresh instance
  // recomputes them from the same clusters.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  PairStretchScratch scratch_;  // reused every frame, so that sensing allocates nothing once warm
  ClusterCandidatePairs candidates_;  // derived from the clusters when none given
};

void PairDistance::execute(const Params& param, const Inlets& in, Outlets& out) {
  const PointPairs& candidates = candidates_.choose(clusters(), in.candidates);
  const RestAndCurrentFrames sensed = rest_and_current_frames(motion(), frame(), param.rest_frame);
  const FrameView& now = sensed.now;
  const FrameView& rest = sensed.rest;
  PairStretchOptions options;
  options.threshold = static_cast<float>(param.threshold);
  options.relative = param.relative;
  try {
    out.max_stretch = sense_stretched_pairs(now, rest, candidates, options, out.pairs, scratch_);
  } catch (const std::out_of_range& e) {
    throw ComponentError(std::string(e.what()) + "; candidates must name points of the motion");
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::PairDistance)
