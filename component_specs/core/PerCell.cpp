#include "PerCell.generated.hpp"

#include "morphomap/clusters/nearest_cell.hpp"
#include "morphomap/clusters/publish_clustering.hpp"

namespace morphomap_pack_core {

class PerCell final : public PerCellBase {
 public:
  // The members are scratch, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<glm::vec3> centre_, point_, query_;
  std::vector<std::uint8_t> usable_;
  std::vector<std::uint32_t> nearest_;  // per cell id: its nearest point
};

void PerCell::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const unsigned dim = clustered_cell_dimension(gmap(), param.dimension);
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  if (points.empty()) throw ComponentError("the motion has no points");
  cell_centres(gmap(), dim, centre_);
  const std::uint32_t n = points.size();
  // per point: the cells that chose it (counting sort into CSR)
  std::vector<std::uint32_t> choice;
  std::vector<std::uint32_t> count(std::size_t{n} + 1, 0);
  std::vector<std::uint32_t> cells_in_order;
  foreach_cell(gmap(), dim, [&](Dart x) { cells_in_order.push_back(gmap().cell_id(dim, x)); });
  // The nearest point of every cell centre through a bucket grid of the points (not points x
  // cells): the same answer, ties to the lowest point index.
  point_.resize(n);
  for (std::uint32_t p = 0; p < n; ++p) point_[p] = points[p];
  usable_.assign(n, 1);
  query_.resize(cells_in_order.size());
  for (std::size_t k = 0; k < cells_in_order.size(); ++k) query_[k] = centre_[cells_in_order[k]];
  nearest_.clear();
  if (!query_.empty()) {
    const FrameView queries(&query_.data()->x, static_cast<std::uint32_t>(query_.size()), 3);
    nearest_centres(point_, usable_, queries, nearest_);
  }
  for (const std::uint32_t nearest : nearest_) {
    choice.push_back(nearest);
    ++count[nearest + 1];
  }
  std::vector<std::uint32_t> point_offsets{0}, point_list, cell_offsets{0},
      cell_list(cells_in_order.size());
  std::vector<std::uint32_t> start(n, 0);
  std::uint32_t running = 0;
  for (std::uint32_t p = 0; p < n; ++p) {
    start[p] = running;
    running += count[p + 1];
    if (count[p + 1] == 0) continue;
    point_list.push_back(p);
    point_offsets.push_back(static_cast<std::uint32_t>(point_list.size()));
    cell_offsets.push_back(running);
  }
  for (std::size_t i = 0; i < cells_in_order.size(); ++i)
    cell_list[start[choice[i]]++] = cells_in_order[i];
  publish_clustering(clusters(), gmap(), dim, std::move(point_offsets), std::move(point_list),
                     std::move(cell_offsets), std::move(cell_list), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::PerCell)
