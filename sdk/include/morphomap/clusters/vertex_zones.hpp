#pragma once
// Which clusters each vertex of the map follows, and how much: the rule every zone animator
// shares (docs/design/0009-resolution-decoupling.md). A vertex v follows the clusters of its
// incident cells (cells of the clusters' dimension that have a dart in v's orbit) and nothing
// else, with weight
//     w_k(v) = (1 / |F(v)|) * sum over the incident cells c of v of weight(k, c)
// (weight 1 for members of clusters without weights, 0 for cells outside k). An unsew that
// splits v leaves each lip only the cells on its side, so once the local clusterer has pruned
// the zones, a lip follows nothing from the other side.
//
// The table follows the map and the clusters locally: after a frame that only unsewed links and
// dropped memberships (a tear and core.UpdateZones), only the vertices split by the broken links
// and those of the cells that left a cluster are computed again, and a vertex split off gets an
// entry of its own at the end; anything else rebuilds it. Either way every vertex's clusters and
// weights are those of the full computation (entries may come in another order). The blends are
// data-parallel over vertices, each writing only its own position.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class VertexZones {
 public:
  /// Brings the table up to date when the clusters or the topology changed since the last call;
  /// true if it did. `map` must have cell ids for the clusters' dimension (a global clusterer
  /// binds them).
  bool update(const GMap& map, const Clusters& clusters);
  /// Whether the last update that did something rebuilt every entry (for tests and benchmarks).
  bool last_update_was_full() const { return full_; }

  std::size_t vertex_count() const { return vertex_.size(); }
  /// The vertex cell id of entry i.
  std::uint32_t vertex(std::size_t i) const { return vertex_[i]; }
  /// Entry i's clusters, ascending, and their weights w_k(v) (> 0 only).
  std::span<const std::uint32_t> clusters(std::size_t i) const {
    return {cluster_.data() + start_[i], count_[i]};
  }
  std::span<const float> weights(std::size_t i) const {
    return {weight_.data() + start_[i], count_[i]};
  }

 private:
  struct Scratch {
    std::vector<std::uint32_t> incident;
    std::vector<std::pair<std::uint32_t, float>> acc;
  };
  void rebuild(const GMap& map, const Clusters& clusters);
  bool update_locally(const GMap& map, const Clusters& clusters,
                      std::span<const LinkChange> changes, std::span<const ClusterCell> dropped);
  void touch(const GMap& map, Dart x);
  void recompute_touched(const GMap& map, const Clusters& clusters);
  void place(std::size_t entry, const std::uint32_t* clusters, const float* weights,
             std::uint32_t count);

  const Clusters* clusters_ = nullptr;
  std::uint64_t membership_ = ~std::uint64_t{0};
  JournalMark mark_;
  bool full_ = false;
  std::vector<std::uint32_t> vertex_, start_, count_, room_;  // per entry
  std::vector<Dart> dart_;                                    // per entry: a dart of its vertex
  std::vector<std::uint32_t> entry_of_;                       // per vertex cell id, or ~0
  std::vector<std::uint32_t> cluster_;
  std::vector<float> weight_;
  std::size_t unused_ = 0;  // slots left behind by entries that moved to the end
  CellDarts cell_darts_;    // of the clusters' dimension
  std::vector<std::uint32_t> touched_, stamp_;  // entries to compute again; per entry: last run
  std::uint32_t run_ = 0;
  Scratch scratch_;
};

/// Per point: its displacement from frame `rest` to frame `now`, in double.
void point_displacements(const FrameView& now, const FrameView& rest,
                         std::vector<glm::dvec3>& displacement);

/// Weighted cluster average: every vertex moves from its rest position by
///     D(v) = A + sum_k w_k(v) (d_k - A) / sum_k w_k(v)
/// where d_k is the mean displacement of cluster k's points and A is d_k of the vertex's
/// heaviest cluster (ties: lowest), so equal displacements give exactly that displacement.
/// A vertex that follows no cluster stays at rest.
void blend_cluster_average(const VertexZones& zones, const Clusters& clusters,
                           std::span<const glm::dvec3> point_displacement,
                           std::span<const glm::vec3> rest, std::span<glm::vec3> position,
                           std::vector<glm::dvec3>& cluster_displacement);

/// Inverse distance (Shepard): every point p of the vertex's clusters weighs
///     sum over the vertex's clusters k holding p of w_k(v) / |r(v) - r(p)|^power
/// (r: rest positions of the vertex and of the point at the rest frame); D(v) is the weighted
/// mean of the points' displacements, anchored at the heaviest point as above. A point at the
/// vertex's rest position (distance 0) gives its displacement exactly.
void blend_inverse_distance(const VertexZones& zones, const Clusters& clusters,
                            std::span<const glm::dvec3> point_displacement,
                            const FrameView& rest_points, double power,
                            std::span<const glm::vec3> rest, std::span<glm::vec3> position);

}  // namespace morphomap
