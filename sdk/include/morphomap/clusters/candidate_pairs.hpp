#pragma once
// The candidate pairs a pair sensor watches when its inlet gives none: every pair of points of two
// neighbouring clusters, derived again only when the clusters' revision changes, so that a sensor
// allocates nothing per frame while the clusters stay.

#include <cstdint>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/component/ports.hpp"

namespace morphomap {

class ClusterCandidatePairs {
 public:
  /// `given` when it is not empty, else the neighbour point pairs of `clusters` (cached).
  const PointPairs& choose(const Clusters& clusters, const PointPairs& given) {
    if (clusters.revision() != revision_) {
      neighbour_point_pairs(clusters, from_clusters_);
      revision_ = clusters.revision();
    }
    return given.empty() ? from_clusters_ : given;
  }

 private:
  PointPairs from_clusters_;
  std::uint64_t revision_ = ~std::uint64_t{0};
};

}  // namespace morphomap
