#include "neighbour_pairs.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace morphomap::clusters_detail {

namespace {
constexpr std::size_t kPairChunk = 65536;
}  // namespace

void sorted_neighbour_pairs(const GMap& map, const Clusters& clusters,
                            std::vector<ClusterPair>& pairs, std::vector<std::uint32_t>& links) {
  const unsigned d = clusters.cell_dimension();
  const std::size_t n = map.capacity();
  const std::size_t chunks = (n + kPairChunk - 1) / kPairChunk;
  // each fixed chunk of darts collects its pairs alone, so the collection is the same bytes
  // whatever the threads
  std::vector<std::vector<ClusterPair>> found(chunks);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t c = r.begin(); c != r.end(); ++c) {
          const std::size_t end = std::min(n, (c + 1) * kPairChunk);
          for (std::size_t i = c * kPairChunk; i < end; ++i) {
            const auto x = static_cast<Dart>(i);
            if (!map.is_alive(x)) continue;
            const Dart y = map.alpha(d, x);
            if (y <= x) continue;  // free (y == x), or seen from the other side
            for (const std::uint32_t a : clusters.clusters_of_cell(map.cell_id(d, x)))
              for (const std::uint32_t b : clusters.clusters_of_cell(map.cell_id(d, y)))
                if (a != b) found[c].push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
          }
        }
      });
  // counting sort by the first cluster, then each (short) run sorted and made unique
  const std::size_t k = clusters.size();
  std::vector<std::uint32_t> start(k + 1, 0);
  std::size_t total = 0;
  for (const auto& part : found) {
    total += part.size();
    for (const ClusterPair& p : part) ++start[std::size_t{p.a} + 1];
  }
  for (std::size_t a = 1; a <= k; ++a) start[a] += start[a - 1];
  std::vector<ClusterPair> sorted(total);
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (const auto& part : found)
    for (const ClusterPair& p : part) sorted[cursor[p.a]++] = p;
  pairs.clear();
  pairs.reserve(total);
  links.clear();
  for (std::size_t a = 0; a < k; ++a) {
    const auto first = sorted.begin() + start[a], last = sorted.begin() + start[a + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it) {
      if (pairs.empty() || !(pairs.back() == *it)) {
        pairs.push_back(*it);
        links.push_back(0);
      }
      ++links.back();
    }
  }
}

}  // namespace morphomap::clusters_detail
