#include "neighbour_pairs.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace morphomap::clusters_detail {

namespace {
constexpr std::size_t kPairChunk = 65536;
}  // namespace

namespace {

/// A pair and how many (link, cluster, cluster) triples make it one.
struct CountedPair {
  ClusterPair pair;
  std::uint32_t links = 0;
};

/// The pairs across the links of darts [begin, end), each link once (from its smaller dart), sorted
/// and counted into `out`; `raw` is scratch.
void count_chunk(const GMap& map, const Clusters& clusters, std::size_t begin, std::size_t end,
                 std::vector<ClusterPair>& raw, std::vector<CountedPair>& out) {
  const unsigned d = clusters.cell_dimension();
  raw.clear();
  for (std::size_t i = begin; i < end; ++i) {
    const auto x = static_cast<Dart>(i);
    if (!map.is_alive(x)) continue;
    const Dart y = map.alpha(d, x);
    if (y <= x) continue;  // free (y == x), or seen from the other side
    for (const std::uint32_t a : clusters.clusters_of_cell(map.cell_id(d, x)))
      for (const std::uint32_t b : clusters.clusters_of_cell(map.cell_id(d, y)))
        if (a != b) raw.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  }
  std::sort(raw.begin(), raw.end());
  out.clear();
  for (const ClusterPair& p : raw) {
    if (out.empty() || !(out.back().pair == p)) out.push_back({p, 0});
    ++out.back().links;
  }
}

}  // namespace

void sorted_neighbour_pairs(const GMap& map, const Clusters& clusters,
                            std::vector<ClusterPair>& pairs, std::vector<std::uint32_t>& links) {
  const std::size_t n = map.capacity();
  const std::size_t chunks = (n + kPairChunk - 1) / kPairChunk;
  // each fixed chunk of darts counts its pairs alone, so the collection is the same whatever the
  // threads; counting per chunk keeps only distinct pairs (a link crosses about 16 pairs of
  // overlapping zones, so the raw pairs of a big map would not fit)
  std::vector<std::vector<CountedPair>> found(chunks);
  tbb::enumerable_thread_specific<std::vector<ClusterPair>> raw;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c)
                        count_chunk(map, clusters, c * kPairChunk,
                                    std::min(n, (c + 1) * kPairChunk), raw.local(), found[c]);
                    });
  // counting sort by the first cluster, then each (short) run sorted and its counts summed
  const std::size_t k = clusters.size();
  std::vector<std::uint32_t> start(k + 1, 0);
  std::size_t total = 0;
  for (const auto& part : found) {
    total += part.size();
    for (const CountedPair& p : part) ++start[std::size_t{p.pair.a} + 1];
  }
  for (std::size_t a = 1; a <= k; ++a) start[a] += start[a - 1];
  std::vector<CountedPair> sorted(total);
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (const auto& part : found)
    for (const CountedPair& p : part) sorted[cursor[p.pair.a]++] = p;
  pairs.clear();
  links.clear();
  for (std::size_t a = 0; a < k; ++a) {
    const auto first = sorted.begin() + start[a], last = sorted.begin() + start[a + 1];
    std::sort(first, last,
              [](const CountedPair& x, const CountedPair& y) { return x.pair < y.pair; });
    for (auto it = first; it != last; ++it) {
      if (pairs.empty() || !(pairs.back() == it->pair)) {
        pairs.push_back(it->pair);
        links.push_back(0);
      }
      links.back() += it->links;
    }
  }
}

}  // namespace morphomap::clusters_detail
