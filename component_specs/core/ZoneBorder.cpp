#include "ZoneBorder.generated.hpp"

#include <algorithm>
#include <cmath>

#include "morphomap/clusters/zones.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap_pack_core {

class ZoneBorder final : public ZoneBorderBase {
 public:
  // The owners are a cache of the clusters (rebuilt when their memberships change, locally after
  // drops), the rest scratch: a fresh instance selects the same cells.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  void update_owners(const Params& param);
  void rest_centres(unsigned d);
  double default_scale() const;
  template <class F>
  bool candidates_from_zones(F&& passes);

  std::vector<std::uint32_t> owner_;  // per cell id of the clusters' dimension
  const Clusters* owners_of_ = nullptr;
  std::uint64_t owners_membership_ = ~std::uint64_t{0};
  ZoneIrregularity irregularity_;
  std::vector<glm::vec3> rest_centre_;  // per cell id
  std::vector<std::uint32_t> corners_;
  std::vector<morphomap::ClusterPair> wanted_;  // zone pairs of the sensed point pairs, sorted
  std::vector<std::uint32_t> zones_;            // the zones of the wanted pairs
  std::vector<Dart> candidates_;                // darts that pass, ascending
  std::vector<std::pair<std::uint32_t, Dart>> by_cell_;  // ((d-1)-cell, passing dart)
  morphomap::CellDarts cell_darts_;                      // of the clusters' dimension
};

/// The rest centre of every cell of dimension d: the noise must stay where the cloth was.
void ZoneBorder::rest_centres(unsigned d) {
  const std::string& name = gmap().has_attribute(kVertex, "rest_position")
                                ? std::string("rest_position")
                                : kPositionAttribute;
  auto corner = gmap().attribute<glm::vec3>(kVertex, name);
  rest_centre_.assign(gmap().cell_id_capacity(d), glm::vec3(0.0f));
  corners_.assign(rest_centre_.size(), 0);
  for (Dart x = 0; x < gmap().capacity(); ++x) {
    if (!gmap().is_alive(x)) continue;
    rest_centre_[gmap().cell_id(d, x)] += corner[x];
    ++corners_[gmap().cell_id(d, x)];
  }
  for (std::size_t c = 0; c < rest_centre_.size(); ++c)
    if (corners_[c]) rest_centre_[c] /= static_cast<float>(corners_[c]);
}

/// 4 times the mean rest length of the edges (a dart to its alpha_0), which tears do not change.
double ZoneBorder::default_scale() const {
  const std::string& name = gmap().has_attribute(kVertex, "rest_position")
                                ? std::string("rest_position")
                                : kPositionAttribute;
  auto corner = gmap().attribute<glm::vec3>(kVertex, name);
  double length = 0.0;
  std::size_t edges = 0;
  for (Dart x = 0; x < gmap().capacity(); ++x) {
    if (!gmap().is_alive(x) || gmap().is_free(0, x)) continue;
    const glm::vec3 e = corner[x] - corner[gmap().alpha(0, x)];
    length += std::sqrt(static_cast<double>(e.x * e.x + e.y * e.y + e.z * e.z));
    ++edges;
  }
  return edges && length > 0.0 ? 4.0 * length / static_cast<double>(edges) : 1.0;
}

/// The owner of every cell: all of them when the clusters or the parameters changed, only the
/// cells that left a zone after Clusters::drop_memberships (a tear pruned by core.UpdateZones).
void ZoneBorder::update_owners(const Params& param) {
  const auto dropped =
      owners_of_ == &clusters() ? clusters().dropped_since(owners_membership_) : std::nullopt;
  const bool same_params = irregularity_.amplitude == param.irregularity &&
                           irregularity_.seed == static_cast<std::uint64_t>(param.seed);
  if (dropped && same_params && owner_.size() == clusters().cell_index_size()) {
    zone_owners_of_cells(clusters(), rest_centre_, irregularity_, *dropped, owner_);
  } else {
    rest_centres(clusters().cell_dimension());
    irregularity_.amplitude = param.irregularity;
    irregularity_.seed = static_cast<std::uint64_t>(param.seed);
    irregularity_.scale = param.scale > 0.0          ? param.scale
                          : param.irregularity > 0.0 ? default_scale()
                                                     : 1.0;
    zone_owners(clusters(), rest_centre_, irregularity_, owner_);
  }
  owners_of_ = &clusters();
  owners_membership_ = clusters().membership_revision();
}

void ZoneBorder::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.cells.dimension = static_cast<unsigned>(param.dimension);
  out.cells.darts.clear();
  if (clusters().empty()) return;
  // the owners are a table of the zones: built on the first frame, kept up to date on the others,
  // so that the frame that first senses a pair does not pay for all of them
  update_owners(param);
  cell_darts_.sync(gmap(), clusters().cell_dimension());  // a pass over the map on frame 0 only
  if (in.pairs.empty()) return;
  const unsigned d = clusters().cell_dimension();
  if (d == 0 || static_cast<unsigned>(param.dimension) + 1 != d)
    throw ComponentError("dimension " + std::to_string(param.dimension) + ": the clusters hold " +
                         std::to_string(d) + "-cells, so the border cells are of dimension " +
                         std::to_string(d == 0 ? 0 : d - 1));
  const unsigned k = d - 1;
  const std::size_t darts = gmap().capacity();
  wanted_.clear();
  for (const PointPair& p : in.pairs)
    for (const std::uint32_t a : clusters().clusters_of_point(p.a))
      for (const std::uint32_t b : clusters().clusters_of_point(p.b))
        if (a != b) wanted_.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  if (wanted_.empty()) return;
  std::sort(wanted_.begin(), wanted_.end());
  wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
  gmap().enable_cell_ids(k);
  const auto owner_of = [&](Dart x) {
    const std::uint32_t c = gmap().cell_id(d, x);
    return c < owner_.size() ? owner_[c] : kNoCell;
  };
  // x sews a cell owned by a zone of a sensed pair to one owned by the other zone
  const auto passes = [&](Dart x) {
    const Dart y = gmap().alpha(d, x);
    if (y == x) return false;
    const std::uint32_t a = owner_of(x), b = owner_of(y);
    if (a == b || a == kNoCell || b == kNoCell) return false;
    return std::binary_search(wanted_.begin(), wanted_.end(),
                              a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  };
  candidates_.clear();
  if (!candidates_from_zones(passes))
    for (Dart x = 0; x < darts; ++x)
      if (gmap().is_alive(x) && passes(x)) candidates_.push_back(x);
  // each (d-1)-cell once, by its smallest dart that passes, in ascending order of those darts
  by_cell_.clear();
  for (const Dart x : candidates_) by_cell_.emplace_back(gmap().cell_id(k, x), x);
  std::sort(by_cell_.begin(), by_cell_.end());
  for (std::size_t i = 0; i < by_cell_.size(); ++i)
    if (i == 0 || by_cell_[i].first != by_cell_[i - 1].first)
      out.cells.darts.push_back(by_cell_[i].second);
  std::sort(out.cells.darts.begin(), out.cells.darts.end());
}

/// The darts that pass, ascending, found from the cells the zones of the wanted pairs own (every
/// passing dart lies in one); false, leaving the scan of every dart to the caller, when those
/// zones hold more cells than the map has darts over 8.
template <class F>
bool ZoneBorder::candidates_from_zones(F&& passes) {
  zones_.clear();
  for (const ClusterPair& p : wanted_) zones_.insert(zones_.end(), {p.a, p.b});
  std::sort(zones_.begin(), zones_.end());
  zones_.erase(std::unique(zones_.begin(), zones_.end()), zones_.end());
  std::size_t cells = 0;
  for (const std::uint32_t z : zones_) cells += clusters().cells(z).size();
  if (8 * cells > gmap().capacity()) return false;
  const unsigned d = clusters().cell_dimension();
  for (const std::uint32_t z : zones_)
    for (const std::uint32_t c : clusters().cells(z)) {
      if (c >= owner_.size() || owner_[c] != z) continue;
      const Dart start = cell_darts_.dart_of(gmap(), c);
      if (start == kNoDart) continue;
      foreach_dart_of_cell(gmap(), d, start, [&](Dart x) {
        if (passes(x)) candidates_.push_back(x);
      });
    }
  std::sort(candidates_.begin(), candidates_.end());
  return true;
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ZoneBorder)
