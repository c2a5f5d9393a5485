#pragma once
// The cluster-average animator (paper, section 5.1) as a data-parallel SDK routine: every vertex
// cell moves from its rest position by the mean displacement of the AFS points of the clusters of
// the cells around it, each point counted once.
//
// Which points a vertex follows changes only with the topology or the clusters, so it is kept
// between frames as one list per vertex cell (ascending point indices) and a frame is a gather:
// each vertex sums its points' displacements in that order, the same bits with one thread or
// many. After a frame that only tore cells apart along the clusters' dimension, only the vertex
// cells the torn links touch get new lists (the map's change journal names them); anything else
// (new memberships, sews, another map) lists every vertex again.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// State kept by the caller between frames.
class ClusterAverageCache {
 public:
  /// Brings the per-vertex point lists up to date with `map` and `clusters`.
  void sync(const GMap& map, const Clusters& clusters);
  /// Whether vertex cell v was in use at the last sync.
  bool in_use(std::uint32_t v) const { return v < count_.size() && count_[v] != kUnused; }
  /// The points vertex cell v follows, ascending (empty for an unused id).
  std::span<const std::uint32_t> points_of_vertex(std::uint32_t v) const {
    if (!in_use(v)) return {};
    return {points_.data() + start_[v], count_[v]};
  }
  std::size_t vertex_ids() const { return count_.size(); }
  /// Whether the last sync listed every vertex again (for tests and benchmarks).
  bool last_sync_was_full() const { return full_; }
  std::vector<glm::dvec3>& displacement() { return displacement_; }

 private:
  static constexpr std::uint32_t kUnused = ~std::uint32_t{0};
  void list_all(const GMap& map, const Clusters& clusters);
  bool list_torn(const GMap& map, const Clusters& clusters);

  CellDarts vertices_;
  // vertex cell v follows points_[start_[v], start_[v] + count_[v]); count_ is kUnused for an id
  // not in use. Lists rewritten after a tear go to the end; the old ones stay until a full listing.
  std::vector<std::uint32_t> start_, count_, points_;
  std::size_t listed_ = 0;  // points in current lists (points_ minus the abandoned ones)
  const Clusters* clusters_ = nullptr;
  std::uint64_t membership_ = 0;
  JournalMark mark_;
  bool full_ = false;
  std::vector<glm::dvec3> displacement_;
  std::vector<std::uint32_t> faces_seen_, points_seen_;  // scratch of list_torn
};

/// positions[vc] = rest[vc] + mean displacement (now - then) of the points of the clusters of the
/// cells of dimension clusters.cell_dimension() around vertex cell vc; rest[vc] for a vertex with
/// no clustered cell. Points past the frames' size are ignored. `positions` and `rest` are indexed
/// by vertex cell id and must cover map.cell_id_capacity(kVertex).
void cluster_average_positions(const GMap& map, const Clusters& clusters, const FrameView& now,
                               const FrameView& then, std::span<const glm::vec3> rest,
                               std::span<glm::vec3> positions, ClusterAverageCache& cache);

}  // namespace morphomap
