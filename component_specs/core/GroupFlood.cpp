#include "GroupFlood.generated.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "morphomap/clusters/publish_clustering.hpp"

namespace morphomap_pack_core {

class GroupFlood final : public GroupFloodBase {
 public:
  // centre_ and the adjacency are scratch, recomputed from the map by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<glm::vec3> centre_;
  std::vector<std::uint32_t> adj_offsets_, adj_;
};

void GroupFlood::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim = clustered_cell_dimension(gmap(), param.dimension);
  const long long f = clustering_frame(motion(), frame(), param.frame);
  // The groups, in the order given (empty: every group of the motion, in its order).
  std::vector<const PointGroup*> groups;
  {
    for (const std::string& name : param.groups) {
      const PointGroup* found = nullptr;
      for (const auto& g : motion().groups())
        if (g.name == name) found = &g;
      if (!found) {
        std::string known;
        for (const auto& g : motion().groups()) known += (known.empty() ? "" : ", ") + g.name;
        throw ComponentError("the motion has no point group \"" + name +
                             "\"; its groups: " + (known.empty() ? std::string("none") : known));
      }
      groups.push_back(found);
    }
    if (param.groups.empty())  // every group of the motion
      for (const auto& g : motion().groups()) groups.push_back(&g);
  }
  if (groups.empty())
    throw ComponentError("the motion has no point groups to cluster by (a scene's \"groups\")");
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  for (const PointGroup* g : groups) {
    if (g->points.empty()) throw ComponentError("point group \"" + g->name + "\" is empty");
    for (const std::uint32_t p : g->points)
      if (p >= points.size())
        throw ComponentError("point group \"" + g->name + "\" names point " + std::to_string(p) +
                             " but the motion has " + std::to_string(points.size()));
  }
  cell_centres(gmap(), dim, centre_);
  const std::size_t cells = centre_.size();
  std::vector<std::uint8_t> live(cells, 0);
  foreach_cell(gmap(), dim, [&](Dart x) { live[gmap().cell_id(dim, x)] = 1; });
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> owner(cells, kNone);
  auto squared = [](glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = a - b;
    return d.x * d.x + d.y * d.y + d.z * d.z;
  };
  if (param.mode == Mode::nearest) {
    // each cell joins the group of its nearest point (ties: the group listed first)
    for (std::size_t c = 0; c < cells; ++c) {
      if (!live[c]) continue;
      float best = std::numeric_limits<float>::infinity();
      for (std::uint32_t k = 0; k < groups.size(); ++k)
        for (const std::uint32_t p : groups[k]->points) {
          const float d2 = squared(centre_[c], points[p]);
          if (d2 < best) best = d2, owner[c] = k;
        }
    }
  } else {
    // one seed per group (the cell nearest its centroid), then rings of sewn cells: each group's
    // cells are connected, and a cell reached by several groups in one ring goes to the first
    // listed
    cell_adjacency(gmap(), dim, adj_offsets_, adj_);
    std::vector<std::uint32_t> frontier, next;
    for (std::uint32_t k = 0; k < groups.size(); ++k) {
      glm::dvec3 centroid(0.0);
      for (const std::uint32_t p : groups[k]->points) centroid += glm::dvec3(points[p]);
      centroid /= static_cast<double>(groups[k]->points.size());
      std::uint32_t seed = kNone;
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t c = 0; c < cells; ++c) {
        const float d2 = squared(centre_[c], glm::vec3(centroid));
        if (live[c] && owner[c] == kNone && d2 < best)
          best = d2, seed = static_cast<std::uint32_t>(c);
      }
      if (seed == kNone)
        throw ComponentError("no cell is left to seed point group \"" + groups[k]->name + "\"");
      owner[seed] = k;
      frontier.push_back(seed);
    }
    while (!frontier.empty()) {
      next.clear();
      for (std::uint32_t k = 0; k < groups.size(); ++k)
        for (const std::uint32_t c : frontier) {
          if (owner[c] != k) continue;
          for (std::uint32_t a = adj_offsets_[c]; a < adj_offsets_[c + 1]; ++a)
            if (owner[adj_[a]] == kNone) {
              owner[adj_[a]] = k;
              next.push_back(adj_[a]);
            }
        }
      std::sort(next.begin(), next.end());
      frontier.swap(next);
    }
  }
  std::vector<std::uint32_t> point_offsets{0}, point_list, cell_offsets{0}, cell_list;
  for (std::uint32_t k = 0; k < groups.size(); ++k) {
    point_list.insert(point_list.end(), groups[k]->points.begin(), groups[k]->points.end());
    point_offsets.push_back(static_cast<std::uint32_t>(point_list.size()));
    for (std::size_t c = 0; c < cells; ++c)
      if (owner[c] == k) cell_list.push_back(static_cast<std::uint32_t>(c));
    cell_offsets.push_back(static_cast<std::uint32_t>(cell_list.size()));
  }
  publish_clustering(clusters(), gmap(), dim, std::move(point_offsets), std::move(point_list),
                     std::move(cell_offsets), std::move(cell_list), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::GroupFlood)
