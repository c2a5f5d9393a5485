#include "morphomap/clusters/clusters.hpp"

#include <stdexcept>
#include <string>

namespace morphomap {

namespace {
void check_offsets(const std::vector<std::uint32_t>& offsets, std::size_t items, const char* what) {
  if (offsets.empty() || offsets.front() != 0 || offsets.back() != items)
    throw std::invalid_argument(std::string("clusters: ") + what + " offsets must start at 0 and end at " +
                                std::to_string(items));
  for (std::size_t k = 1; k < offsets.size(); ++k)
    if (offsets[k] < offsets[k - 1])
      throw std::invalid_argument(std::string("clusters: ") + what + " offsets decrease at cluster " +
                                  std::to_string(k - 1));
}
}  // namespace

void Clusters::assign(unsigned cell_dimension, std::vector<std::uint32_t> point_offsets,
                      std::vector<std::uint32_t> points, std::vector<std::uint32_t> cell_offsets,
                      std::vector<Dart> cells) {
  check_offsets(point_offsets, points.size(), "point");
  check_offsets(cell_offsets, cells.size(), "cell");
  if (point_offsets.size() != cell_offsets.size())
    throw std::invalid_argument("clusters: " + std::to_string(point_offsets.size() - 1) + " clusters of points but " +
                                std::to_string(cell_offsets.size() - 1) + " of cells");
  cell_dimension_ = cell_dimension;
  point_offsets_ = std::move(point_offsets);
  points_ = std::move(points);
  cell_offsets_ = std::move(cell_offsets);
  cells_ = std::move(cells);
}

void Clusters::clear() {
  point_offsets_.clear();
  points_.clear();
  cell_offsets_.clear();
  cells_.clear();
}

}  // namespace morphomap
