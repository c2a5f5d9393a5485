// @helpers
#include <memory>

#include "morphomap/clusters/pair_stretch.hpp"

// @members
// a morphomap::PairStretchScratch (declared in the snippet's file only), reused every frame so
// that sensing allocates nothing once warm
std::shared_ptr<void> scratch_;
morphomap::ClusterCandidatePairs candidates_;  // derived from the clusters when none given

// @process
const PointPairs& candidates = candidates_.choose(clusters, in.candidates);
const RestAndCurrentFrames sensed = rest_and_current_frames(motion, frame, param.rest_frame);
const FrameView& now = sensed.now;
const FrameView& rest = sensed.rest;
PairStretchOptions options;
options.threshold = static_cast<float>(param.threshold);
options.relative = param.relative;
if (!scratch_) scratch_ = std::make_shared<PairStretchScratch>();
try {
  out.max_stretch = sense_stretched_pairs(now, rest, candidates, options, out.pairs,
                                          *static_cast<PairStretchScratch*>(scratch_.get()));
} catch (const std::out_of_range& e) {
  throw ComponentError(std::string(e.what()) + "; candidates must name points of the motion");
}

// @stateless
// The scratch and the candidate pairs (a cache keyed by the clusters revision): a fresh instance
// recomputes them from the same clusters.
