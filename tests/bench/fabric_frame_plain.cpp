#include "fabric_frame_plain.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
#include "pull_motion.hpp"

namespace morphomap::bench {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
constexpr unsigned kFaceDim = 2;
}  // namespace

PlainFabric::PlainFabric(unsigned side, std::shared_ptr<const MotionSource> motion)
    : motion_(std::move(motion)) {
  if (motion_->points() != side * side)
    throw std::invalid_argument("plain fabric: one point per quad expected");
  QuadGridOptions grid;
  grid.width = grid.height = side;
  grid.cell_size = {kCellSize, kCellSize, 0.0f};
  map_ = make_quad_grid(grid);
  map_.enable_cell_ids(kFaceDim);
  // point p sits at the centre of quad p, which owns darts [8p, 8p + 8)
  const std::uint32_t n = side * side;
  std::vector<std::uint32_t> offsets(n + 1), points(n), cells(n);
  for (std::uint32_t p = 0; p < n; ++p) {
    offsets[p + 1] = p + 1;
    points[p] = p;
    cells[p] = map_.cell_id(kFaceDim, 8 * p);
  }
  clusters_.assign(kFaceDim, offsets, std::move(points), offsets, std::move(cells));
  clusters_.bind(map_);
  clusters_.rebuild_neighbours(map_);
  auto position = map_.attribute<glm::vec3>(kVertex, kPositionAttribute);
  map_.add_attribute<glm::vec3>(kVertex, "rest_position").column().values() =
      position.column().values();
  mesh_.rebuild(map_);
}

void PlainFabric::sense(std::uint32_t f) {
  if (clusters_.revision() != candidates_revision_) {
    neighbour_point_pairs(clusters_, candidates_);
    candidates_revision_ = clusters_.revision();
  }
  PairStretchOptions options;
  options.threshold = 1.25f;
  sense_stretched_pairs(motion_->frame(f), motion_->frame(0), candidates_, options, sensed_,
                        stretch_scratch_);
}

// the edges between the two clusters of each sensed pair, once each, by ascending dart
void PlainFabric::select() {
  selected_.clear();
  wanted_.clear();
  for (const PointPair& p : sensed_)
    for (const std::uint32_t a : clusters_.clusters_of_point(p.a))
      for (const std::uint32_t b : clusters_.clusters_of_point(p.b))
        if (a != b) wanted_.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  std::sort(wanted_.begin(), wanted_.end());
  wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
  shared_cells(map_, clusters_, wanted_, selected_, shared_scratch_);
}

// unsew alpha_2 at each selected edge; created: the smallest dart of each new vertex cell. The
// grid has no recycled vertex id, so new cells have new ids and lie at the unsewn links' darts.
void PlainFabric::modify() {
  unsewn_.clear();
  created_.clear();
  if (selected_.empty()) return;
  const std::size_t ids_before = map_.cell_id_capacity(kVertex);
  touched_.clear();
  for (const Dart x : selected_) {
    if (map_.is_free(kFaceDim, x)) continue;
    for (const Dart y : {x, map_.alpha(0, x)}) {
      touched_.push_back(y);
      touched_.push_back(map_.alpha(kFaceDim, y));
    }
    map_.unsew(kFaceDim, x);
    unsewn_.push_back(x);
  }
  existed_.assign(map_.cell_id_capacity(kVertex) - ids_before, 0);
  for (const Dart y : touched_) {
    const std::uint32_t c = map_.cell_id(kVertex, y);
    if (c < ids_before || existed_[c - ids_before]) continue;
    existed_[c - ids_before] = 1;
    Dart smallest = y;
    foreach_dart_of_cell(map_, kVertex, y, [&](Dart z) { smallest = std::min(smallest, z); });
    created_.push_back(smallest);
  }
  std::sort(created_.begin(), created_.end());
}

void PlainFabric::update_clusters() {
  if (created_.empty()) return;
  clusters_.adopt_split_cells(map_);
  clusters_.rebuild_neighbours(map_);
}

void PlainFabric::animate(std::uint32_t f) {
  auto position = map_.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto rest = map_.attribute<glm::vec3>(kVertex, "rest_position");
  cluster_average_positions(map_, clusters_, motion_->frame(f), motion_->frame(0),
                            rest.column().values(), position.column().values(), average_cache_);
}

LineTimes PlainFabric::frame(std::uint32_t f) {
  LineTimes t;
  auto start = Clock::now();
  sense(f);
  t.sensing = ms_since(start);
  start = Clock::now();
  select();
  t.selection = ms_since(start);
  start = Clock::now();
  modify();
  t.modification = ms_since(start);
  start = Clock::now();
  update_clusters();
  t.cluster_update = ms_since(start);
  start = Clock::now();
  animate(f);
  t.animation = ms_since(start);
  start = Clock::now();
  mesh_.update(map_);
  t.geometry = ms_since(start);
  return t;
}

}  // namespace morphomap::bench
