#pragma once
// The baseline of fabric_frame_bench: the fabric tearing model's frame written as one plain C++
// function over the kernel and the SDK's routines (no components, no ports, no engine, no pack).
// Same steps, same algorithms, same results as the model through the host: sensing, selection,
// modification, cluster update, animation, then the flat mesh a viewer uploads.

#include <cstdint>
#include <memory>
#include <vector>

#include "morphomap/clusters/cluster_average.hpp"
#include "morphomap/clusters/clusters.hpp"
#include "morphomap/clusters/pair_stretch.hpp"
#include "morphomap/clusters/shared_cells.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap::bench {

/// Milliseconds of one frame, per line.
struct LineTimes {
  double sensing = 0, selection = 0, modification = 0, cluster_update = 0, animation = 0,
         geometry = 0;
};

class PlainFabric {
 public:
  /// The initial lines: the side x side grid (cell size kCellSize) and one cluster per point,
  /// keeping the quad whose centre is the point's position at frame 0.
  PlainFabric(unsigned side, std::shared_ptr<const MotionSource> motion);
  /// One frame of every per-frame line.
  LineTimes frame(std::uint32_t f);

  const GMap& map() const { return map_; }
  const FlatMesh& mesh() const { return mesh_; }
  std::size_t unsewn_last_frame() const { return unsewn_.size(); }

 private:
  void sense(std::uint32_t f);
  void select();
  void modify();
  void update_clusters();
  void animate(std::uint32_t f);

  std::shared_ptr<const MotionSource> motion_;
  GMap map_{2};
  Clusters clusters_;
  FlatMesh mesh_;
  // per-frame buffers, reused
  std::vector<PointPair> candidates_, sensed_;
  std::uint64_t candidates_revision_ = ~std::uint64_t{0};
  PairStretchScratch stretch_scratch_;
  std::vector<ClusterPair> wanted_;
  SharedCellsScratch shared_scratch_;
  std::vector<Dart> selected_, unsewn_, touched_, created_;
  std::vector<std::uint8_t> existed_;
  ClusterAverageCache average_cache_;
};

}  // namespace morphomap::bench
