#include "FloodKeepAtLeast.generated.hpp"

#include <algorithm>
#include <limits>

#include "morphomap/clusters/nearest_cell.hpp"
#include "morphomap/clusters/publish_clustering.hpp"

namespace morphomap_pack_core {

class FloodKeepAtLeast final : public FloodKeepAtLeastBase {
 public:
  // The centres, the adjacency and the seeds are scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<glm::vec3> centre_;
  std::vector<std::uint32_t> adj_offsets_, adj_;
  std::vector<std::uint32_t> seed_;
};

void FloodKeepAtLeast::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim =
      param.dimension < 0 ? gmap().dimension() : static_cast<unsigned>(param.dimension);
  if (dim > gmap().dimension() || dim == 0)
    throw ComponentError("dimension " + std::to_string(dim) + " is not a cell dimension of this " +
                         std::to_string(gmap().dimension()) +
                         "-map that vertices can be matched to (1.." +
                         std::to_string(gmap().dimension()) + ")");
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  cell_centres(gmap(), dim, centre_);
  cell_adjacency(gmap(), dim, adj_offsets_, adj_);
  const std::size_t cells = centre_.size();
  // live cells: the ids some dart carries
  std::vector<std::uint8_t> live(cells, 0);
  foreach_cell(gmap(), dim, [&](Dart x) { live[gmap().cell_id(dim, x)] = 1; });
  const std::uint32_t n = points.size();
  std::vector<std::vector<std::uint32_t>> kept(n);
  // (1) seeds: the nearest live centre of each point, through a bucket grid (not points x cells)
  nearest_centres(centre_, live, points, seed_);
  for (std::uint32_t p = 0; p < n; ++p)
    if (seed_[p] != std::numeric_limits<std::uint32_t>::max()) kept[p].push_back(seed_[p]);
  // (2) cover, ring by ring
  constexpr long long kUnreached = -1;
  std::vector<long long> ring(cells, kUnreached);
  std::vector<std::uint32_t> added_by(cells, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::size_t> frontier_begin(n, 0), frontier_end(n, 0);
  for (std::uint32_t p = 0; p < n; ++p) {
    for (const std::uint32_t c : kept[p]) ring[c] = 0;
    frontier_end[p] = kept[p].size();
  }
  for (long long r = 1;; ++r) {
    bool grew = false;
    for (std::uint32_t p = 0; p < n; ++p) {
      const std::size_t end = kept[p].size();
      for (std::size_t i = frontier_begin[p]; i < frontier_end[p]; ++i) {
        const std::uint32_t c = kept[p][i];
        for (std::uint32_t j = adj_offsets_[c]; j < adj_offsets_[c + 1]; ++j) {
          const std::uint32_t m = adj_[j];
          if ((ring[m] != kUnreached && ring[m] != r) || added_by[m] == p) continue;
          ring[m] = r;
          added_by[m] = p;
          kept[p].push_back(m);
          grew = true;
        }
      }
      frontier_begin[p] = end;
      frontier_end[p] = kept[p].size();
    }
    if (!grew) break;
  }
  // (3) keep at least `keep`, best first
  const auto keep = static_cast<std::size_t>(param.keep);
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t p = 0; p < n; ++p) {
    auto& mine = kept[p];
    if (mine.empty() || mine.size() >= keep) continue;
    const glm::vec3 q = points[p];
    while (mine.size() < keep) {
      candidates.clear();
      for (const std::uint32_t c : mine)
        for (std::uint32_t j = adj_offsets_[c]; j < adj_offsets_[c + 1]; ++j)
          if (std::find(mine.begin(), mine.end(), adj_[j]) == mine.end())
            candidates.push_back(adj_[j]);
      if (candidates.empty()) break;
      std::uint32_t best_cell = candidates.front();
      float best = std::numeric_limits<float>::infinity();
      for (const std::uint32_t c : candidates) {
        const glm::vec3 e = centre_[c] - q;
        const float d2 = e.x * e.x + e.y * e.y + e.z * e.z;
        if (d2 < best || (d2 == best && c < best_cell)) {
          best = d2;
          best_cell = c;
        }
      }
      mine.push_back(best_cell);
    }
  }
  // flatten: cluster p = {point p; its cells, ascending}
  std::vector<std::uint32_t> point_offsets(n + 1), point_list(n), cell_offsets(n + 1, 0), cell_list;
  for (std::uint32_t p = 0; p < n; ++p) {
    point_offsets[p + 1] = p + 1;
    point_list[p] = p;
    std::sort(kept[p].begin(), kept[p].end());
    cell_list.insert(cell_list.end(), kept[p].begin(), kept[p].end());
    cell_offsets[p + 1] = static_cast<std::uint32_t>(cell_list.size());
  }
  publish_clustering(clusters(), gmap(), dim, std::move(point_offsets), std::move(point_list),
                     std::move(cell_offsets), std::move(cell_list), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::FloodKeepAtLeast)
