#pragma once
// Zones: overlapping, weighted clusters that tie a few AFS points to many cells, so that a coarse
// motion drives a fine map (docs/design/0009-resolution-decoupling.md).
//
// A zone is one point and the cells a flood from the point's seed cell reaches: the seed is the
// live cell whose centre is nearest the point (ties: lowest cell id), so any point layout works
// (quad centres, mesh vertices, scattered particles) without knowing how the motion was made.
// Each cell of a zone has a weight that falls from the seed to 0 at the zone's rim, with the
// geometric distance from the point or with the topological distance (rings of cells) from the
// seed. After a tear, prune_detached_zone_cells() drops the cells a zone can no longer reach
// through its own sewn cells, which is what stops interpolation across the tear.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/cell_darts.hpp"

namespace morphomap {

inline constexpr std::uint32_t kNoCell = ~std::uint32_t{0};

enum class ZoneFalloff : std::uint8_t {
  geometric,    // by the distance from the zone's point to the cell's centre
  topological,  // by the number of rings of sewn cells from the zone's seed
};

struct ZoneOptions {
  unsigned dimension = 2;     // of the clustered cells (faces of a 2-map)
  std::size_t zone_size = 1;  // target cells per zone (ties with the last cell are all taken)
  ZoneFalloff falloff = ZoneFalloff::geometric;
};

/// One zone per point (cluster k = {point k; its cells}), grown best first from the seed through
/// cells sewn along alpha_dimension — by distance to the point (geometric) or by ring
/// (topological), ties by lowest cell id — until it holds zone_size cells (and every cell tied
/// with the last one). The zone's radius R is the key of the first cell left out (no cell left:
/// 1.25 times the last key, so every member keeps a weight); a member at key t weighs
/// (1 - (t / R)^2)^2 (t the distance or the ring), in (0, 1]. Cells that no zone reached (far
/// from every point) then join, breadth first, the zone of the covered cell that reaches them
/// first, and such a zone's R becomes 1.25 times its largest key, so every cell of a component
/// holding a seed is in some zone. Cells of each zone ascending.
/// Replaces the clusters (with weights), binds them to the map and rebuilds their neighbours. The
/// (dimension - 1)-cells are numbered first (what a border tear reports), so that the first tear
/// does not renumber the map under the caches that follow its journal.
void flood_zones(GMap& map, const FrameView& points, const ZoneOptions& options,
                 Clusters& clusters);

/// Every zone keeps the cells it reaches from its seed (its cell of largest weight, ties:
/// lowest id) through its own cells sewn along alpha_d; the others leave it. Kept cells keep
/// their weights. Returns the memberships dropped (0: the clusters are untouched). The caller
/// rebuilds the neighbours.
std::size_t prune_detached_zone_cells(GMap& map, Clusters& clusters);

/// What core.UpdateZones does after a modification, kept local to the change: new cells of the
/// clusters' dimension join the clusters of the cell they came from (Clusters::adopt_split_cells),
/// every zone keeps the cells it still reaches from its seed (as prune_detached_zone_cells), and
/// the neighbour pairs follow (Clusters::rebuild_neighbours). The same clusters as those three
/// calls. When the map's journal names the links changed since the last update and nothing but
/// this updater changed the memberships since, only the zones holding a cell on either side of a
/// changed link are walked again (each from its seed through its own cells, in parallel), and
/// their lost cells are dropped in place: a tearing frame costs the zones along the tear, not the
/// map. Otherwise (first update, a sew, another epoch, memberships changed elsewhere) it walks
/// every zone, the same way.
class ZoneUpdate {
 public:
  /// Returns the memberships dropped.
  std::size_t apply(GMap& map, Clusters& clusters);
  /// Whether apply() would change nothing: it has seen these clusters as they are and the map's
  /// journal says nothing changed since. A local clusterer calls apply() otherwise, so that the
  /// walk of every zone an update first needs is paid on a frame that does not tear.
  bool up_to_date(const GMap& map, const Clusters& clusters) const;
  /// Whether the last apply() pruned every zone (for tests and benchmarks).
  bool last_was_full() const { return full_; }
  /// The zones the last apply() walked.
  std::span<const std::uint32_t> walked_zones() const { return zones_; }

 private:
  bool can_update_locally(const GMap& map, const Clusters& clusters,
                          std::span<const LinkChange> changes) const;
  void collect_zones(const GMap& map, const Clusters& clusters,
                     std::span<const LinkChange> changes);
  void walk_zones(const GMap& map, const Clusters& clusters);

  const Clusters* clusters_ = nullptr;
  std::uint64_t membership_ = ~std::uint64_t{0};
  JournalMark mark_;
  CellDarts cell_darts_;
  bool full_ = false;
  std::vector<std::uint32_t> zones_;       // walked by the last local update, ascending
  std::vector<std::uint32_t> zone_stamp_;  // per zone: the update that last listed it
  std::uint32_t stamp_ = 0;
  std::vector<ClusterCell> dropped_;
};

/// A seeded, smooth, deterministic perturbation of zone ownership, for ragged borders.
struct ZoneIrregularity {
  double amplitude = 0.0;  // added to weights in [-amplitude, amplitude]; 0: none
  double scale = 1.0;      // length over which the noise varies (> 0)
  std::uint64_t seed = 0;
};

/// Per cell id (size: the clusters' cell index size): the zone that owns the cell — largest
/// weight plus irregularity noise of (cell centre / scale, seed, zone), ties lowest zone — or
/// kNoCell for a cell in no zone. `centres` are indexed by cell id (rest centres: the noise
/// must not move with the motion).
void zone_owners(const Clusters& clusters, std::span<const glm::vec3> centres,
                 const ZoneIrregularity& irregularity, std::vector<std::uint32_t>& owner);

/// zone_owners() for the listed cells only (the others keep their owner): what a cell selector
/// recomputes after Clusters::drop_memberships, from the cells dropped. `owner` covers every cell.
void zone_owners_of_cells(const Clusters& clusters, std::span<const glm::vec3> centres,
                          const ZoneIrregularity& irregularity,
                          std::span<const ClusterCell> changed, std::vector<std::uint32_t>& owner);

/// Smooth value noise in [-1, 1]: trilinear between hashed lattice values of (seed, salt).
double value_noise(const glm::dvec3& x, std::uint64_t seed, std::uint64_t salt);

}  // namespace morphomap
