#pragma once
// Cell counts of a whole map fast enough for every frame of a million-face model (run reports):
// numbered dimensions from their ids, the other orbits by a data-parallel count whose result
// does not depend on the thread count, and the previous counts again when the map has not
// changed since. Same numbers as cell_counts() (traversal.hpp) on a valid map.

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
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

/// Names the connected components of a map (one label per live dart, equal labels for one
/// component) and keeps the names true through frames that only unsew, from the change journal:
/// a broken link whose two darts still share a numbered cell changes nothing; otherwise the two
/// sides are explored in turns until they meet or one side runs out, and a side that runs out is a
/// component of its own, named afresh. A piece torn off costs about its own size, the rest of the
/// map nothing. See docs/design/0014-change-journal.md.
class ComponentNames {
 public:
  /// Brings the names up to date after `changes` (all since the names were last true) and adjusts
  /// `count`, the number of components then; false (names unchanged) when the changes are not
  /// all unsews or the names are not known: count and name again then.
  bool update(const GMap& m, std::span<const LinkChange> changes, std::size_t& count);
  /// The labels to overwrite with a full naming, then named(end) with labels all below `end`.
  std::vector<std::uint32_t>& labels() { return labels_; }
  void named(std::uint32_t end) {
    next_label_ = end;
    known_ = true;
  }

 private:
  enum class Meeting { met, first_alone, second_alone };
  Meeting explore_in_turns(const GMap& m, Dart first, Dart second);
  void name_afresh(std::span<const Dart> component);

  bool known_ = false;
  std::vector<std::uint32_t> labels_;  // per dart
  std::uint32_t next_label_ = 0;
  // scratch: per dart, which exploration saw it (two stamps per exploration: one per side)
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
  std::vector<Dart> side_[2];
  // per numbered dimension and cell id: the batch that last saw it and the first end seen there
  std::vector<std::vector<std::uint32_t>> cell_batch_, cell_end_;
  std::uint32_t batch_ = 0;
  std::vector<std::uint32_t> end_parent_;  // union-find over the ends of the broken links
  std::vector<Dart> ends_;
  std::unordered_map<std::uint32_t, Dart> witness_;  // old label -> a dart of its witness group
};

/// parallel_cell_counts that remembers its last answer: asked again about a map with no change in
/// its journal since (GMap::changes_since), the counts are returned as they are; numbered
/// dimensions are read from their ids, and the connected components are carried through frames
/// that only unsew (ComponentNames). Anything the journal cannot tell counts again.
class CellCensus {
 public:
  const std::vector<std::size_t>& count(const GMap& m);
  /// Whether the last count() reused the previous counts.
  bool reused() const { return reused_; }
  /// Whether the last count() carried the components over instead of counting them.
  bool components_carried() const { return components_incremental_; }
  void forget() { known_ = false; }

 private:
  bool known_ = false, reused_ = false, components_incremental_ = false;
  JournalMark mark_;
  std::vector<std::size_t> counts_;
  std::vector<std::uint32_t> parent_;
  ComponentNames components_;
};

}  // namespace morphomap
