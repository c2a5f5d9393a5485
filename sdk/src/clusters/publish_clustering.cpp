#include "morphomap/clusters/publish_clustering.hpp"

#include <utility>

namespace morphomap {

void publish_clustering(Clusters& clusters, GMap& map, unsigned cell_dimension,
                        std::vector<std::uint32_t> point_offsets, std::vector<std::uint32_t> points,
                        std::vector<std::uint32_t> cell_offsets, std::vector<std::uint32_t> cells,
                        std::vector<PointPair>& neighbour_pairs) {
  clusters.assign(cell_dimension, std::move(point_offsets), std::move(points),
                  std::move(cell_offsets), std::move(cells));
  clusters.bind(map);
  clusters.rebuild_neighbours(map);
  neighbour_point_pairs(clusters, neighbour_pairs);
}

}  // namespace morphomap
