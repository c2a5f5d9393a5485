#include "EdgesAcross.generated.hpp"

#include <algorithm>

#include "morphomap/topology/cell_darts.hpp"

namespace morphomap_pack_core {

class EdgesAcross final : public EdgesAcrossBase {
 public:
  // The vertex table is rebuilt from the map by a fresh instance.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  /// The smallest dart of w's edge that is still sewn along alpha_n, or kNoDart.
  Dart sewn_edge(Dart w) const;

  /// Length over rest length of the pair's points.
  double stretch(const RestAndCurrentFrames& at, const PointPair& p) const;
  /// The edges cutting across p at p.b that are still sewn, appended to `out`.
  void cuts_of(const PointPair& p, std::vector<Dart>& out);
  /// The cuts of the sensed pairs this frame takes (local_maxima, max_new_cracks), into `out`.
  void pick_cuts(const Params& param, std::span<const PointPair> sensed, std::vector<Dart>& out);

  CellDarts vertices_;  // one dart per vertex cell, kept up to date from frame to frame
  struct LivePair {
    double ratio;              // its stretch
    std::uint32_t pair;        // index in the sensed pairs
    std::uint32_t begin, end;  // its cuts in cut_darts_
  };
  std::vector<LivePair> live_;
  std::vector<Dart> cut_darts_;
  std::vector<std::uint8_t> used_;  // per point: in a cut this frame
};

Dart EdgesAcross::sewn_edge(Dart w) const {
  const unsigned n = gmap().dimension();
  Dart smallest = kNoDart;
  foreach_dart_of_cell(gmap(), kEdge, w, [&](Dart z) {
    if (!gmap().is_free(n, z)) smallest = std::min(smallest, z);
  });
  return smallest;
}

double EdgesAcross::stretch(const RestAndCurrentFrames& at, const PointPair& p) const {
  const double rest = glm::distance(glm::dvec3(at.rest[p.a]), glm::dvec3(at.rest[p.b]));
  const double now = glm::distance(glm::dvec3(at.now[p.a]), glm::dvec3(at.now[p.b]));
  return rest > 0.0 ? now / rest : now;
}

void EdgesAcross::cuts_of(const PointPair& p, std::vector<Dart>& out) {
  for (const std::uint32_t c : clusters().cells(p.a)) {
    const Dart start = vertices_.dart_of(gmap(), c);
    if (start == kNoDart) continue;
    // x at a, on an edge whose other end y is at b; the face of x and y meets b again at the
    // other edge alpha_1(y)
    foreach_dart_of_cell(gmap(), kVertex, start, [&](Dart x) {
      const Dart y = gmap().alpha(0, x);
      if (y == x || !clusters().cluster_has_cell(p.b, gmap().cell_id(kVertex, y))) return;
      if (const Dart e = sewn_edge(gmap().alpha(1, y)); e != kNoDart) out.push_back(e);
    });
  }
}

void EdgesAcross::pick_cuts(const Params& param, std::span<const PointPair> sensed,
                            std::vector<Dart>& out) {
  const RestAndCurrentFrames at = rest_and_current_frames(motion(), frame(), param.rest_frame);
  const std::uint32_t n = std::min(at.now.size(), at.rest.size());
  // the sensed pairs that still have an edge to cut (their cuts kept), most stretched first
  live_.clear();
  cut_darts_.clear();
  for (std::size_t k = 0; k < sensed.size(); ++k) {
    const PointPair& p = sensed[k];
    if (p.a >= n || p.b >= n || p.a >= clusters().size() || p.b >= clusters().size()) continue;
    const auto begin = static_cast<std::uint32_t>(cut_darts_.size());
    cuts_of(p, cut_darts_);
    const auto end = static_cast<std::uint32_t>(cut_darts_.size());
    if (end != begin) live_.push_back({stretch(at, p), static_cast<std::uint32_t>(k), begin, end});
  }
  std::stable_sort(live_.begin(), live_.end(),
                   [](const LivePair& x, const LivePair& y) { return x.ratio > y.ratio; });
  // a point takes part in one cut a frame, its most stretched; an edge with an end on a tear (a
  // vertex a tear split) is relieved by it; at most max_new_cracks cuts a frame
  used_.assign(n, 0);
  long long cuts = 0;
  for (const LivePair& live : live_) {
    const PointPair& p = sensed[live.pair];
    if (param.local_maxima && (used_[p.a] || used_[p.b])) continue;
    if (param.local_maxima &&
        (clusters().cells(p.a).size() > 1 || clusters().cells(p.b).size() > 1))
      continue;
    if (param.max_new_cracks >= 0 && cuts >= param.max_new_cracks) break;
    ++cuts;
    used_[p.a] = used_[p.b] = 1;
    out.insert(out.end(), cut_darts_.begin() + live.begin, cut_darts_.begin() + live.end);
  }
}

void EdgesAcross::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.cells.dimension = kEdge;
  out.cells.darts.clear();
  if (clusters().empty()) return;
  if (clusters().cell_dimension() != kVertex || gmap().dimension() < 2)
    throw ComponentError("the clusters hold " + std::to_string(clusters().cell_dimension()) +
                         "-cells: EdgesAcross follows a mesh clustered by its vertices "
                         "(core.SourceVertices); clusters of faces or volumes: core.SharedCells");
  gmap().enable_cell_ids(kEdge);
  vertices_.sync(gmap(), kVertex);
  pick_cuts(param, in.pairs, out.cells.darts);
  std::sort(out.cells.darts.begin(), out.cells.darts.end());
  out.cells.darts.erase(std::unique(out.cells.darts.begin(), out.cells.darts.end()),
                        out.cells.darts.end());
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::EdgesAcross)
