#pragma once
// Sensing the stretch of point pairs, data-parallel and deterministic: what a pair-distance sensor
// does every frame over millions of candidate pairs.
//
// The candidates are cut into fixed chunks (their size does not depend on the number of threads);
// each chunk flags its pairs and counts them in parallel, then an ordered compaction writes the
// sensed pairs in candidate order. The output is therefore the same bytes with one thread or many.

#include <cstdint>
#include <span>
#include <vector>

#include "morphomap/component/ports.hpp"
#include "morphomap/motion/afs.hpp"

namespace morphomap {

struct PairStretchOptions {
  float threshold = 1.5f;
  /// true: a pair is sensed when distance / rest distance > threshold (0 for a zero rest
  /// distance); false: when distance > threshold.
  bool relative = true;
};

/// Scratch kept by the caller from frame to frame, so sensing allocates nothing once warm.
struct PairStretchScratch {
  std::vector<std::uint32_t> chunk_counts;
  std::vector<float> chunk_largest;
  std::vector<std::uint8_t> flags;
};

/// Writes into `sensed` (resized) the candidates over the threshold, in candidate order, and
/// returns the largest ratio (relative) or distance among all candidates (0 when there are none).
/// Throws std::out_of_range naming the first candidate (in candidate order) whose point is not in
/// `now` or `rest`; `sensed` is then left empty.
double sense_stretched_pairs(const FrameView& now, const FrameView& rest,
                             std::span<const PointPair> candidates,
                             const PairStretchOptions& options, std::vector<PointPair>& sensed,
                             PairStretchScratch& scratch);

}  // namespace morphomap
