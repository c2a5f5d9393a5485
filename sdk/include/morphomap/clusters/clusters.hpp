#pragma once
// The clusters state variable: the free association between motion and topology. A cluster is a
// set of AFS points and a set of topological cells (one dart each, all of one dimension); clusters
// may overlap. The inverse index (cell -> clusters) is what animators read every frame.
//
// Storage is flat (offsets into shared arrays), so a whole-map pass touches no per-cluster
// allocation. Updaters rebuild the index after they change memberships.

#include <cstdint>
#include <span>
#include <vector>

#include "morphomap/topology/dart.hpp"

namespace morphomap {

class Clusters {
 public:
  /// The dimension of the cells clusters hold (faces of a 2-map, volumes of a 3-map, ...).
  unsigned cell_dimension() const { return cell_dimension_; }
  std::size_t size() const { return point_offsets_.empty() ? 0 : point_offsets_.size() - 1; }
  bool empty() const { return size() == 0; }

  /// Replaces everything: cluster k has points[point_offsets[k], point_offsets[k+1]) and cells
  /// likewise. Offsets have size() + 1 entries, starting at 0.
  void assign(unsigned cell_dimension, std::vector<std::uint32_t> point_offsets, std::vector<std::uint32_t> points,
              std::vector<std::uint32_t> cell_offsets, std::vector<Dart> cells);
  void clear();

  std::span<const std::uint32_t> points(std::size_t cluster) const {
    return {points_.data() + point_offsets_[cluster], point_offsets_[cluster + 1] - point_offsets_[cluster]};
  }
  std::span<const Dart> cells(std::size_t cluster) const {
    return {cells_.data() + cell_offsets_[cluster], cell_offsets_[cluster + 1] - cell_offsets_[cluster]};
  }

 private:
  unsigned cell_dimension_ = 0;
  std::vector<std::uint32_t> point_offsets_, points_;
  std::vector<std::uint32_t> cell_offsets_;
  std::vector<Dart> cells_;
};

}  // namespace morphomap
