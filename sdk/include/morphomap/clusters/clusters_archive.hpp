#pragma once
// Clusters in a checkpoint: the memberships, their weights, the neighbour pairs and the revision
// exactly as they were (neighbours may lag behind the map until an updater rebuilds them, so they
// are saved, not recomputed). The inverse indices are rebuilt on load; scratch is not saved.

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/component/state_archive.hpp"

namespace morphomap {

struct ClustersArchive {
  static void save(const Clusters& clusters, StateWriter& archive);
  /// Throws SerializationError when the archive is truncated or its offsets are inconsistent.
  static void load(Clusters& clusters, StateReader& archive);
};

}  // namespace morphomap
