#pragma once
// The cluster-average animator (paper, section 5.1) as a data-parallel SDK routine: every vertex
// cell moves from its rest position by the mean displacement of the AFS points of the clusters of
// the cells around it, each point counted once.
//
// Vertex cells are processed in parallel, each by one task that walks its own orbit and sums in
// the orbit's order (first-seen cells, clusters ascending, first-seen points), so every vertex gets
// the same bits with one thread or many. One dart per vertex cell (the smallest) is kept between
// frames and recomputed only when the topology changed.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// State kept by the caller between frames.
class ClusterAverageCache {
 public:
  /// The smallest dart of every vertex cell of `map` (kNoDart for an unused id), recomputed when
  /// the map's topology differs from the last call's.
  std::span<const Dart> vertex_darts(const GMap& map);
  std::vector<glm::dvec3>& displacement() { return displacement_; }

 private:
  std::vector<Dart> vertex_darts_;
  const GMap* map_ = nullptr;
  std::size_t capacity_ = 0;
  TopologyEvents events_{};
  std::vector<glm::dvec3> displacement_;
};

/// positions[vc] = rest[vc] + mean displacement (now - then) of the points of the clusters of the
/// cells of dimension clusters.cell_dimension() around vertex cell vc; rest[vc] for a vertex with
/// no clustered cell. Points past the frames' size are ignored. `positions` and `rest` are indexed
/// by vertex cell id and must cover map.cell_id_capacity(kVertex).
void cluster_average_positions(const GMap& map, const Clusters& clusters, const FrameView& now,
                               const FrameView& then, std::span<const glm::vec3> rest,
                               std::span<glm::vec3> positions, ClusterAverageCache& cache);

}  // namespace morphomap
