#pragma once
// The clusters state variable: the free association between motion and topology. A cluster is a
// set of AFS points and a set of topological cells, all of one dimension (faces of a 2-map,
// volumes of a 3-map, ...), each cell named by its cell id (GMap::cell_id); clusters may overlap.
//
// Storage is flat: per cluster, offsets into one shared array of points and one of cells (CSR).
// Two inverse indices are kept beside them, also CSR: cell id -> clusters (what animators read
// every frame) and point -> clusters (what cell selectors read to go from a sensed point pair to
// clusters). Every updater goes through assign() or inherit(), which rebuild both indices, so they
// are never stale. Queries allocate nothing.
//
// Neighbours are the pairs of distinct clusters A < B such that a cell of A and a cell of B are
// sewn along alpha_d (d the cell dimension): in a 2-map, faces that share an edge. They are the
// candidate pairs of sensors; rebuild_neighbours() brings them up to date with the map after a
// change. adopt_split_cells() and rebuild_neighbours() read the map's change journal, so after a
// frame that tore k links they cost O(k) (plus one merge of the neighbour list), not a pass over
// the map; their results are those of the full computation, which they fall back to when the
// journal cannot tell.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/component/ports.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/dart.hpp"

namespace morphomap {

class GMap;

/// Two cluster indices, a < b.
struct ClusterPair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  friend bool operator==(const ClusterPair&, const ClusterPair&) = default;
  friend auto operator<=>(const ClusterPair&, const ClusterPair&) = default;
};

/// A membership: `cluster` holds `cell`.
struct ClusterCell {
  std::uint32_t cluster = 0;
  std::uint32_t cell = 0;
  friend bool operator==(const ClusterCell&, const ClusterCell&) = default;
  friend auto operator<=>(const ClusterCell&, const ClusterCell&) = default;
};

class Clusters {
 public:
  /// The name of the cell attribute (std::uint32_t, on cells of the cluster dimension) that
  /// bind() creates: the id of the cell each cell descends from. An unsew that splits a cell
  /// copies it into the new cell, which is how updaters find where a new cell came from.
  static inline const std::string kOriginAttribute = "cluster_origin";

  /// The dimension of the cells clusters hold.
  unsigned cell_dimension() const { return cell_dimension_; }
  std::size_t size() const { return point_offsets_.empty() ? 0 : point_offsets_.size() - 1; }
  bool empty() const { return size() == 0; }
  /// Changes on every change (assign, inherit, clear, weights, neighbours that differ), to a value
  /// no other Clusters object had (copies aside); lets components cache.
  std::uint64_t revision() const { return revision_; }
  /// Changes, likewise, when the memberships or their weights change (assign, inherit, clear,
  /// drop_memberships, set_cell_weights), not when only the neighbours do: what caches of
  /// who-follows-which-points key on.
  std::uint64_t membership_revision() const { return membership_revision_; }

  /// Replaces everything: cluster k has points[point_offsets[k], point_offsets[k+1]) and cells
  /// (cell ids of dimension cell_dimension) likewise. Offsets have size() + 1 entries, start at 0
  /// and never decrease; otherwise std::invalid_argument. Neighbours are cleared.
  void assign(unsigned cell_dimension, std::vector<std::uint32_t> point_offsets,
              std::vector<std::uint32_t> points, std::vector<std::uint32_t> cell_offsets,
              std::vector<std::uint32_t> cells);
  void clear();

  std::span<const std::uint32_t> points(std::size_t cluster) const {
    return {points_.data() + point_offsets_[cluster],
            point_offsets_[cluster + 1] - point_offsets_[cluster]};
  }
  std::span<const std::uint32_t> cells(std::size_t cluster) const {
    return {cells_.data() + cell_offsets_[cluster],
            cell_offsets_[cluster + 1] - cell_offsets_[cluster]};
  }
  /// Total memberships (sum over clusters).
  std::size_t point_memberships() const { return points_.size(); }
  std::size_t cell_memberships() const { return cells_.size(); }

  /// The clusters holding cell id `cell`, ascending; empty for a cell in no cluster.
  std::span<const std::uint32_t> clusters_of_cell(std::uint32_t cell) const {
    if (std::size_t{cell} + 1 >= cell_index_offsets_.size()) return {};
    return {cell_index_.data() + cell_index_offsets_[cell],
            cell_index_offsets_[cell + 1] - cell_index_offsets_[cell]};
  }
  /// The clusters holding AFS point `point`, ascending.
  std::span<const std::uint32_t> clusters_of_point(std::uint32_t point) const {
    if (std::size_t{point} + 1 >= point_index_offsets_.size()) return {};
    return {point_index_.data() + point_index_offsets_[point],
            point_index_offsets_[point + 1] - point_index_offsets_[point]};
  }
  /// The weights of `cell`'s memberships, aligned with clusters_of_cell(cell); empty without
  /// weights.
  std::span<const float> weights_of_cell(std::uint32_t cell) const {
    if (cell_index_weights_.size() != cell_index_.size() ||
        std::size_t{cell} + 1 >= cell_index_offsets_.size())
      return {};
    return {cell_index_weights_.data() + cell_index_offsets_[cell],
            cell_index_offsets_[cell + 1] - cell_index_offsets_[cell]};
  }
  bool cluster_has_cell(std::size_t cluster, std::uint32_t cell) const;

  /// Removes memberships, each held, ascending and unique, with their weights, in one pass over
  /// the storage and one over the cell index (nothing is inverted again). The neighbours are
  /// left to rebuild_neighbours(), which then rechecks only the pairs of the clusters that lost
  /// cells. Returns the memberships removed.
  std::size_t drop_memberships(std::span<const ClusterCell> dropped);
  /// The memberships dropped since membership revision `since` (oldest first) when
  /// drop_memberships() is all that changed the memberships or weights since; nothing when it
  /// cannot tell (an assign, inherit, clear or new weights since, or a log that outgrew the
  /// memberships): the caller then recomputes what it derived.
  std::optional<std::span<const ClusterCell>> dropped_since(std::uint64_t since) const;
  /// One past the largest cell id / point index held (the size the inverse indices cover).
  std::size_t cell_index_size() const {
    return cell_index_offsets_.empty() ? 0 : cell_index_offsets_.size() - 1;
  }
  std::size_t point_index_size() const {
    return point_index_offsets_.empty() ? 0 : point_index_offsets_.size() - 1;
  }

  /// Adds cells to the clusters of others, in one batch: for each (cell, from), `cell` joins every
  /// cluster that holds `from` (and that does not hold it yet). Rebuilds the storage and indices
  /// once; returns the number of memberships added.
  std::size_t inherit(std::span<const std::pair<std::uint32_t, std::uint32_t>> cell_from);

  /// Numbers the cells of the cluster dimension of `map` and gives them the origin attribute, each
  /// cell its own id (clustering time). Global clusterers call it after assign().
  void bind(GMap& map) const;
  /// New cells of `map` (in no cluster, with an origin that is in some) join the clusters of
  /// their origin; then every cell's origin is set to itself. Returns the cells that joined.
  /// Requires bind() to have been called on this map.
  std::size_t adopt_split_cells(GMap& map);

  /// Brings the neighbour pairs up to date with the map (see the file comment): the same pairs as
  /// recomputing them all, which it does when the journal cannot tell what changed, when the
  /// memberships changed since, when a link other than alpha_d changed (it may split or merge
  /// cells), or when rechecking would walk more cells than the clusters hold.
  /// The revision changes only when the pairs differ. Scratch is kept.
  void rebuild_neighbours(const GMap& map);
  /// Whether the last rebuild_neighbours() recomputed every pair (for tests and benchmarks).
  bool last_neighbours_were_full() const { return neighbours_full_; }
  std::span<const ClusterPair> neighbours() const { return neighbours_; }
  bool are_neighbours(std::uint32_t a, std::uint32_t b) const;

  // --- optional weights, one per cell membership (docs/design/0009-resolution-decoupling.md) ---
  // A clusterer that makes overlapping zones says how much each cell belongs to each zone. The
  // weights follow the cells: cells(k)[i] has weight cell_weights(k)[i]. assign() and clear()
  // drop them (a clusterer that has weights sets them again); inherit() gives a new membership
  // the weight its `from` cell has in that cluster.

  /// True when every membership has a weight.
  bool has_cell_weights() const { return !cells_.empty() && cell_weights_.size() == cells_.size(); }
  /// One weight per membership, in the order of the cells (cluster after cluster); a size other
  /// than cell_memberships() or a negative or non-finite weight throws std::invalid_argument.
  void set_cell_weights(std::vector<float> weights);
  /// The weights of cluster k's cells, in the order of cells(k); empty without weights.
  std::span<const float> cell_weights(std::size_t cluster) const {
    if (!has_cell_weights()) return {};
    return {cell_weights_.data() + cell_offsets_[cluster],
            cell_offsets_[cluster + 1] - cell_offsets_[cluster]};
  }
  /// The weight of `cell` in `cluster`: 0 when the cell is not in it, 1 for a member of clusters
  /// without weights.
  float cell_weight(std::size_t cluster, std::uint32_t cell) const;

 private:
  friend struct ClustersArchive;  // checkpoints restore the neighbours and revision as they were
  void rebuild_indices();
  void rebuild_index_weights();
  void restart_drop_log();
  bool update_neighbours_locally(const GMap& map, std::span<const LinkChange> changes,
                                 std::span<const ClusterCell> dropped);
  bool count_neighbours_locally(const GMap& map, std::span<const LinkChange> changes,
                                std::span<const ClusterCell> dropped);
  bool uncount(ClusterPair pair);
  template <class F>
  void held_before(std::uint32_t cell, F&& f) const;
  template <class F>
  void foreach_pair_across(std::uint32_t cx, std::uint32_t cy, F&& f);
  bool clusters_sewn(const GMap& map, std::uint32_t a, std::uint32_t b) const;

  unsigned cell_dimension_ = 0;
  std::uint64_t revision_ = 0;
  std::uint64_t membership_revision_ = 0;
  std::vector<std::uint32_t> point_offsets_, points_;
  std::vector<std::uint32_t> cell_offsets_, cells_;
  std::vector<std::uint32_t> cell_index_offsets_, cell_index_;    // cell id -> clusters
  std::vector<std::uint32_t> point_index_offsets_, point_index_;  // point -> clusters
  std::vector<ClusterPair> neighbours_;                           // sorted, unique
  // per neighbour pair: the (link, cluster, cluster) triples that make it one, or empty
  std::vector<std::uint32_t> link_counts_, scratch_counts_;
  std::vector<float> cell_weights_;        // per membership, or empty
  std::vector<float> cell_index_weights_;  // aligned with cell_index_, or empty
  // memberships dropped since drop_marks_.front().first; mark (revision, first entry after it)
  std::vector<ClusterCell> drop_log_;
  std::vector<std::pair<std::uint64_t, std::size_t>> drop_marks_;
  std::vector<float> scratch_weights_;
  // scratch, reused by inherit / adopt_split_cells
  std::vector<std::uint32_t> scratch_offsets_, scratch_cells_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> scratch_pairs_, scratch_joins_;
  // what the journal-driven updates last saw
  CellDarts cell_darts_;  // of the cluster dimension
  JournalMark adopt_mark_, neighbours_mark_;
  std::uint64_t neighbours_membership_ = ~std::uint64_t{0};
  bool neighbours_full_ = false;
  std::vector<ClusterPair> scratch_affected_, scratch_neighbours_;
  std::vector<ClusterCell> scratch_dropped_by_cell_;  // (cell, cluster)
  std::vector<std::pair<Dart, Dart>> scratch_links_;
  std::vector<std::uint32_t> scratch_pair_rows_;  // per cluster: its first pair in neighbours_
  std::vector<std::pair<std::uint32_t, bool>> scratch_held_;
};

// --- helpers for clusterers (flat, reusing the vectors they are given) ---------------------------

/// The centre of every cell of dimension `dim` (numbered on the way): the mean of the vertex
/// "position" of its darts, indexed by cell id (cells with no live dart get (0, 0, 0)).
void cell_centres(GMap& map, unsigned dim, std::vector<glm::vec3>& centres);
/// Cell adjacency through alpha_dim as CSR over cell ids: the cells sewn to cell c along alpha_dim
/// are adjacent[offsets[c], offsets[c+1]), ascending, without c itself.
void cell_adjacency(GMap& map, unsigned dim, std::vector<std::uint32_t>& offsets,
                    std::vector<std::uint32_t>& adjacent);

/// Every pair of distinct points of two neighbouring clusters (the candidate pairs a sensor
/// watches), into `out` (cleared first; its capacity is kept from frame to frame).
void neighbour_point_pairs(const Clusters& clusters, std::vector<PointPair>& out);

}  // namespace morphomap
