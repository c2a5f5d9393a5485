#pragma once
// Cell counts of a whole map fast enough for every frame of a million-face model (run reports):
// numbered dimensions from their ids, the other orbits by a data-parallel count whose result
// does not depend on the thread count, and the previous counts again when the map has not
// changed since. Same numbers as cell_counts() (traversal.hpp) on a valid map.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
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

/// Names the connected components of a map and keeps the names true through frames that only
/// unsew, from the change journal. A name is kept per node: a cell of the map's top dimension when
/// it is numbered (or of another numbered dimension), else a dart. The ends of the broken links
/// fall in groups that provably still touch (one node); the groups of one old name are explored
/// together, breadth-first from one queue: groups that meet are one piece, a set with nothing left
/// to explore is a component of its own, named afresh, and the last set left keeps the old name
/// unexplored. A piece torn off costs about its own size, the rest of the map nothing. Pieces
/// larger than a 128th of the map are not explored to their end: update() gives up and the caller
/// counts anew, which streams through the map on every core and is cheaper for such pieces.
/// See docs/design/0014-change-journal.md.
class ComponentNames {
 public:
  /// Brings the names up to date after `changes` (all since the names were last true) and adjusts
  /// `count`, the number of components then; false when it cannot (a sew, an unsew that may split
  /// a node, names not known) or when the pieces torn off are too large to explore (then the
  /// names and `count` are left in no useful state). Count and name again then.
  bool update(const GMap& m, std::span<const LinkChange> changes, std::size_t& count);
  /// A full naming: labels() resized to the nodes and filled (all below `end`), then named().
  std::vector<std::uint32_t>& labels() { return labels_; }
  /// node_dimension: the cell dimension of the nodes, or -1 for darts.
  void named(std::uint32_t end, int node_dimension) {
    next_label_ = end;
    node_dim_ = node_dimension;
    known_ = true;
  }

 private:
  void group_by_node(const GMap& m);
  const std::uint32_t* node_id_array(const GMap& m) const;
  std::uint32_t take_stamps(std::uint32_t k);
  /// The components named afresh, or nullopt past the exploration budget.
  std::optional<std::size_t> separate(const GMap& m,
                                      std::span<const std::pair<std::uint32_t, Dart>> groups);

  bool known_ = false;
  int node_dim_ = -1;
  std::vector<std::uint32_t> labels_;  // per node
  std::uint32_t next_label_ = 0;
  std::size_t budget_ = 0;  // nodes the explorations of this update may still reach
  // scratch: per node, which grouping or which source of which exploration saw it
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
  std::vector<Dart> ends_;
  std::vector<std::uint32_t> end_nodes_;
  std::vector<std::pair<std::uint32_t, Dart>> groups_;  // (old name, a dart) per group of ends
  // one exploration: the queue of every source's nodes, in the order they were reached; sets of
  // sources that met, as a union-find, with their nodes not explored yet and the name given
  struct Reached {
    Dart dart;
    std::uint32_t node;
    std::uint32_t source;  // a member of the set that reached it (its root then)
  };
  std::vector<Reached> queue_;
  std::vector<std::uint32_t> set_parent_, pending_, set_label_;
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
