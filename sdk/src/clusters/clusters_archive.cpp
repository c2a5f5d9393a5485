#include "morphomap/clusters/clusters_archive.hpp"

namespace morphomap {

void ClustersArchive::save(const Clusters& clusters, StateWriter& archive) {
  archive.write(clusters.cell_dimension_);
  archive.write(clusters.revision_);
  archive.write(clusters.point_offsets_);
  archive.write(clusters.points_);
  archive.write(clusters.cell_offsets_);
  archive.write(clusters.cells_);
  archive.write(clusters.neighbours_);
  archive.write(clusters.cell_weights_);
}

void ClustersArchive::load(Clusters& clusters, StateReader& archive) {
  const std::size_t start = archive.offset();
  unsigned dimension = 0;
  std::uint64_t revision = 0;
  std::vector<std::uint32_t> point_offsets, points, cell_offsets, cells;
  std::vector<ClusterPair> neighbours;
  archive.read(dimension);
  archive.read(revision);
  archive.read(point_offsets);
  archive.read(points);
  archive.read(cell_offsets);
  archive.read(cells);
  archive.read(neighbours);
  std::vector<float> weights;
  archive.read(weights);
  Clusters loaded;
  if (!point_offsets.empty() || !cell_offsets.empty()) {
    try {
      // assign() checks the offsets and rebuilds the inverse indices
      loaded.assign(dimension, std::move(point_offsets), std::move(points), std::move(cell_offsets),
                    std::move(cells));
    } catch (const std::invalid_argument& e) {
      throw SerializationError(archive.source() + ": the clusters at byte " +
                                   std::to_string(start) + " are inconsistent: " + e.what(),
                               start);
    }
  }
  for (const ClusterPair& k : neighbours)
    if (k.a >= k.b || k.b >= loaded.size())
      throw SerializationError(
          archive.source() + ": the clusters at byte " + std::to_string(start) +
              " name a neighbour pair (" + std::to_string(k.a) + ", " + std::to_string(k.b) +
              ") that is not two clusters a < b of the " + std::to_string(loaded.size()),
          start);
  if (!weights.empty()) {
    try {
      loaded.set_cell_weights(std::move(weights));  // checks one finite weight per membership
    } catch (const std::invalid_argument& e) {
      throw SerializationError(archive.source() + ": the cluster weights at byte " +
                                   std::to_string(start) + " are inconsistent: " + e.what(),
                               start);
    }
  }
  loaded.cell_dimension_ = dimension;
  loaded.neighbours_ = std::move(neighbours);
  loaded.revision_ = revision;
  clusters = std::move(loaded);
}

}  // namespace morphomap
