#pragma once
// Cell counts of a whole map fast enough for every frame of a million-face model (run reports):
// numbered dimensions from their ids, the other orbits by a data-parallel count whose result
// does not depend on the thread count, and the previous counts again when the map has not
// changed since. Same numbers as cell_counts() (traversal.hpp) on a valid map.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// Number of orbits of `mask` among the live darts (count_orbits' number), counted in parallel:
/// O(1) per dart for one involution or two commuting ones (a dart stands for its orbit when it is
/// the smallest of it), otherwise a concurrent union-find over the links, over the cell ids of a
/// numbered dimension whose cells lie inside the orbits when there is one (components over faces
/// rather than darts). `parent` is scratch space, kept by the caller to avoid an allocation.
std::size_t parallel_count_orbits(const GMap& m, OrbitMask mask,
                                  std::vector<std::uint32_t>& parent);

/// Cells of every dimension 0..n+1 (the last: connected components), as cell_counts(m), for a
/// valid map: a numbered dimension's count is cell_id_count(dim) (validate() checks it equals
/// the cells), the others parallel_count_orbits.
std::vector<std::size_t> parallel_cell_counts(const GMap& m, std::vector<std::uint32_t>& parent);

/// parallel_cell_counts that remembers its last answer: when asked again about the same map
/// (same storage, capacity and live darts) with no sew, unsew or removal since
/// (GMap::events()), the counts cannot have changed and are returned as they are. Low-level
/// link/unlink do not count as events: a caller that rewires a map with them between two counts
/// must call forget().
class CellCensus {
 public:
  const std::vector<std::size_t>& count(const GMap& m);
  /// Whether the last count() reused the previous counts.
  bool reused() const { return reused_; }
  void forget() { known_ = false; }

 private:
  bool same_map(const GMap& m) const;

  bool known_ = false, reused_ = false;
  const Dart* storage_ = nullptr;
  std::size_t capacity_ = 0, darts_ = 0;
  TopologyEvents events_;
  std::vector<std::size_t> counts_;
  std::vector<std::uint32_t> parent_;
};

}  // namespace morphomap
