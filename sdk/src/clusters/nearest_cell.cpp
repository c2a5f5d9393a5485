#include "morphomap/clusters/nearest_cell.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/common.hpp>

namespace morphomap {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Centres sorted into a uniform grid of about one bucket per centre (CSR, ascending index in a
/// bucket).
struct BucketGrid {
  glm::vec3 lo{0.0f};
  std::array<float, 3> step{1.0f, 1.0f, 1.0f};
  std::array<long long, 3> count{1, 1, 1};
  std::vector<std::uint32_t> offsets, items;

  long long coordinate(unsigned axis, float v) const {
    const double t = std::floor((static_cast<double>(v) - lo[axis]) / step[axis]);
    return std::clamp(static_cast<long long>(std::isfinite(t) ? t : 0.0), 0LL, count[axis] - 1);
  }
  std::size_t bucket(long long x, long long y, long long z) const {
    return static_cast<std::size_t>((z * count[1] + y) * count[0] + x);
  }
};

BucketGrid make_grid(std::span<const glm::vec3> centres, std::span<const std::uint8_t> usable) {
  BucketGrid g;
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  std::size_t m = 0;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (!usable[c]) continue;
    lo = glm::min(lo, centres[c]);
    hi = glm::max(hi, centres[c]);
    ++m;
  }
  g.lo = lo;
  double volume = 1.0;
  unsigned active = 0;
  for (unsigned a = 0; a < 3; ++a)
    if (hi[a] > lo[a]) {
      volume *= static_cast<double>(hi[a]) - lo[a];
      ++active;
    }
  const double h = active ? std::pow(volume / static_cast<double>(m), 1.0 / active) : 1.0;
  for (unsigned a = 0; a < 3; ++a) {
    if (!(hi[a] > lo[a]) || !(h > 0.0)) continue;
    const double extent = static_cast<double>(hi[a]) - lo[a];
    g.count[a] = std::clamp(static_cast<long long>(extent / h) + 1, 1LL, 1LL << 20);
    // a step a little wider than extent / count keeps the largest centre inside the last bucket
    g.step[a] = static_cast<float>(extent / static_cast<double>(g.count[a]) * (1.0 + 1e-6));
    if (!(g.step[a] > 0.0f)) g.count[a] = 1, g.step[a] = 1.0f;
  }
  const std::size_t buckets = static_cast<std::size_t>(g.count[0] * g.count[1] * g.count[2]);
  g.offsets.assign(buckets + 1, 0);
  std::vector<std::uint32_t> bucket_of(centres.size(), kNone);
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (!usable[c]) continue;
    const glm::vec3 p = centres[c];
    bucket_of[c] = static_cast<std::uint32_t>(
        g.bucket(g.coordinate(0, p.x), g.coordinate(1, p.y), g.coordinate(2, p.z)));
    ++g.offsets[bucket_of[c] + 1];
  }
  for (std::size_t b = 1; b <= buckets; ++b) g.offsets[b] += g.offsets[b - 1];
  g.items.resize(m);
  std::vector<std::uint32_t> cursor(g.offsets.begin(), g.offsets.end() - 1);
  for (std::size_t c = 0; c < centres.size(); ++c)
    if (bucket_of[c] != kNone) g.items[cursor[bucket_of[c]]++] = static_cast<std::uint32_t>(c);
  return g;
}

std::uint32_t nearest_one(const BucketGrid& g, std::span<const glm::vec3> centres,
                          const glm::vec3& q) {
  const std::array<long long, 3> b{g.coordinate(0, q.x), g.coordinate(1, q.y),
                                   g.coordinate(2, q.z)};
  float best = std::numeric_limits<float>::infinity();
  std::uint32_t seed = kNone;
  for (long long r = 0;; ++r) {
    std::array<long long, 3> from{}, to{};
    for (unsigned a = 0; a < 3; ++a) {
      from[a] = std::max(0LL, b[a] - r);
      to[a] = std::min(g.count[a] - 1, b[a] + r);
    }
    for (long long z = from[2]; z <= to[2]; ++z)
      for (long long y = from[1]; y <= to[1]; ++y)
        for (long long x = from[0]; x <= to[0]; ++x) {
          // only the shell of ring r; the inside was searched before
          if (std::max({std::llabs(x - b[0]), std::llabs(y - b[1]), std::llabs(z - b[2])}) != r)
            continue;
          const std::size_t k = g.bucket(x, y, z);
          for (std::uint32_t j = g.offsets[k]; j < g.offsets[k + 1]; ++j) {
            const std::uint32_t c = g.items[j];
            const glm::vec3 e = centres[c] - q;
            const float d2 = e.x * e.x + e.y * e.y + e.z * e.z;
            if (d2 < best || (d2 == best && c < seed)) {
              best = d2;
              seed = c;
            }
          }
        }
    // every centre not searched yet lies beyond a face of the searched box that is not the
    // grid's border: stop once that face is farther than the best (with a margin for rounding)
    double gap = std::numeric_limits<double>::infinity();
    bool all_searched = true;
    for (unsigned a = 0; a < 3; ++a) {
      if (b[a] - r > 0) {
        all_searched = false;
        gap = std::min(
            gap, static_cast<double>(q[a]) - (g.lo[a] + static_cast<double>(b[a] - r) * g.step[a]));
      }
      if (b[a] + r + 1 < g.count[a]) {
        all_searched = false;
        gap = std::min(gap, g.lo[a] + static_cast<double>(b[a] + r + 1) * g.step[a] -
                                static_cast<double>(q[a]));
      }
    }
    if (all_searched) return seed;
    if (seed != kNone && gap > 0.0 && gap * gap * (1.0 - 1e-4) > static_cast<double>(best))
      return seed;
  }
}

}  // namespace

void nearest_centres(std::span<const glm::vec3> centres, std::span<const std::uint8_t> usable,
                     const FrameView& points, std::vector<std::uint32_t>& nearest) {
  nearest.assign(points.size(), kNone);
  if (std::none_of(usable.begin(), usable.end(), [](std::uint8_t u) { return u != 0; })) return;
  const BucketGrid grid = make_grid(centres, usable);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, points.size(), 1024),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      for (std::uint32_t p = r.begin(); p != r.end(); ++p)
                        nearest[p] = nearest_one(grid, centres, points[p]);
                    });
}

}  // namespace morphomap
