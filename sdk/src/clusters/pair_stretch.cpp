#include "morphomap/clusters/pair_stretch.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace morphomap {

namespace {
// Big enough that a task's overhead is noise, small enough for two cores to balance a frame.
constexpr std::size_t kStretchChunk = 16384;
constexpr std::uint32_t kBadPair = ~std::uint32_t{0};
}  // namespace

double sense_stretched_pairs(const FrameView& now, const FrameView& rest,
                             std::span<const PointPair> candidates,
                             const PairStretchOptions& options, std::vector<PointPair>& sensed,
                             PairStretchScratch& scratch) {
  const std::size_t count = candidates.size();
  const std::size_t chunks = (count + kStretchChunk - 1) / kStretchChunk;
  scratch.chunk_counts.assign(chunks, 0);
  scratch.chunk_largest.assign(chunks, 0.0f);
  scratch.flags.resize(count);
  const std::uint32_t points = std::min(now.size(), rest.size());
  const float threshold = options.threshold;
  const bool relative = options.relative;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        const std::size_t end = std::min(count, (c + 1) * kStretchChunk);
                        std::uint32_t selected = 0;
                        float largest = 0.0f;
                        for (std::size_t i = c * kStretchChunk; i < end; ++i) {
                          const auto [a, b] = candidates[i];
                          if (a >= points || b >= points) {
                            selected = kBadPair;  // reported below, in candidate order
                            break;
                          }
                          const float d = glm::distance(now[a], now[b]);
                          float value = d;
                          if (relative) {
                            const float rd = glm::distance(rest[a], rest[b]);
                            value = rd > 0.0f ? d / rd : 0.0f;
                          }
                          largest = std::max(largest, value);
                          const bool over = value > threshold;
                          scratch.flags[i] = over ? 1 : 0;
                          selected += over ? 1u : 0u;
                        }
                        scratch.chunk_counts[c] = selected;
                        scratch.chunk_largest[c] = largest;
                      }
                    });
  sensed.clear();
  std::size_t total = 0;
  float largest = 0.0f;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::uint32_t n = scratch.chunk_counts[c];
    if (n == kBadPair) {
      for (std::size_t i = c * kStretchChunk;; ++i)
        if (candidates[i].a >= points || candidates[i].b >= points)
          throw std::out_of_range("pair " + std::to_string(i) + " (" +
                                  std::to_string(candidates[i].a) + ", " +
                                  std::to_string(candidates[i].b) + ") names a point past the " +
                                  std::to_string(points) + " points of the motion");
    }
    scratch.chunk_counts[c] = static_cast<std::uint32_t>(total);  // now: where the chunk writes
    total += n;
    largest = std::max(largest, scratch.chunk_largest[c]);
  }
  sensed.resize(total);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        std::size_t out = scratch.chunk_counts[c];
                        const std::size_t end = std::min(count, (c + 1) * kStretchChunk);
                        for (std::size_t i = c * kStretchChunk; i < end; ++i)
                          if (scratch.flags[i]) sensed[out++] = candidates[i];
                      }
                    });
  return static_cast<double>(largest);
}

}  // namespace morphomap
