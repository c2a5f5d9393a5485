#include "NearestPoint.generated.hpp"

#include "morphomap/clusters/nearest_cell.hpp"
#include "morphomap/clusters/publish_clustering.hpp"

namespace morphomap_pack_core {

class NearestPoint final : public NearestPointBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<glm::vec3> centre_, point_;
  std::vector<std::uint8_t> usable_;
  std::vector<std::uint32_t> nearest_;
};

void NearestPoint::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim = clustered_cell_dimension(gmap(), param.dimension);
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  if (points.empty()) throw ComponentError("the motion has no points");
  const std::uint32_t n = points.size();
  cell_centres(gmap(), dim, centre_);
  // the cells are the queries and the points the targets: nearest_[c] is the point nearest to the
  // centre of cell c (ties: the lowest point index)
  point_.resize(n);
  for (std::uint32_t p = 0; p < n; ++p) point_[p] = points[p];
  usable_.assign(n, 1);
  if (centre_.empty())
    throw ComponentError("the map has no cell of dimension " + std::to_string(dim));
  const FrameView queries(&centre_.front().x, static_cast<std::uint32_t>(centre_.size()), 3);
  nearest_centres(point_, usable_, queries, nearest_);
  // cluster p = {point p; the live cells nearest to it, ascending ids}: a counting sort by point
  std::vector<std::uint8_t> live(centre_.size(), 0);
  foreach_cell(gmap(), dim, [&](Dart x) { live[gmap().cell_id(dim, x)] = 1; });
  std::vector<std::uint32_t> point_offsets(std::size_t{n} + 1), point_list(n),
      cell_offsets(std::size_t{n} + 1, 0);
  for (std::uint32_t p = 0; p < n; ++p) {
    point_offsets[p + 1] = p + 1;
    point_list[p] = p;
  }
  for (std::size_t c = 0; c < centre_.size(); ++c)
    if (live[c]) ++cell_offsets[std::size_t{nearest_[c]} + 1];
  for (std::uint32_t p = 0; p < n; ++p) cell_offsets[p + 1] += cell_offsets[p];
  std::vector<std::uint32_t> cell_list(cell_offsets[n]);
  std::vector<std::uint32_t> cursor(cell_offsets.begin(), cell_offsets.end() - 1);
  for (std::size_t c = 0; c < centre_.size(); ++c)
    if (live[c]) cell_list[cursor[nearest_[c]]++] = static_cast<std::uint32_t>(c);
  publish_clustering(clusters(), gmap(), dim, std::move(point_offsets), std::move(point_list),
                     std::move(cell_offsets), std::move(cell_list), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::NearestPoint)
