#include "morphomap/topology/split.hpp"

#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "dart_name.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/marker.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

using detail::dart_name;

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw TopologyError(what);
}

void check_alive(const GMap& map, Dart d, const char* operation) {
  if (!map.is_alive(d)) refuse(std::string(operation) + ": " + dart_name(d) + " is not in the map");
}

/// The positions of some vertices before a split, put back after it: the sews that join the new
/// darts to the old vertices merge cells under the column's policy, which need not keep the old
/// value.
class PositionKeeper {
 public:
  PositionKeeper(GMap& map, std::initializer_list<Dart> darts) : map_(map) {
    if (!map.has_attribute(kVertex, kPositionAttribute)) return;
    auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
    for (const Dart d : darts) kept_.emplace_back(d, position[d]);
  }
  void add(Dart d) {
    if (!map_.has_attribute(kVertex, kPositionAttribute)) return;
    kept_.emplace_back(d, map_.attribute<glm::vec3>(kVertex, kPositionAttribute)[d]);
  }
  void restore() {
    if (kept_.empty()) return;
    auto position = map_.attribute<glm::vec3>(kVertex, kPositionAttribute);
    for (const auto& [d, p] : kept_) position[d] = p;
  }

 private:
  GMap& map_;
  std::vector<std::pair<Dart, glm::vec3>> kept_;
};

}  // namespace

FaceCut split_face(GMap& map, Dart d1, Dart d2) {
  const unsigned n = map.dimension();
  if (n < 2 || n > 3)
    refuse("split_face: needs a 2-map or a 3-map, this map has dimension " + std::to_string(n));
  check_alive(map, d1, "split_face");
  check_alive(map, d2, "split_face");
  // Walk the face from d1 leaving by alpha_0: the first dart met at d2's vertex is the one whose
  // alpha_1 link the new edge takes; that fixes which side of the cut keeps d1.
  const Dart d2_other = map.alpha(1, d2);
  Dart e = kNoDart;
  for (Dart x = d1;;) {
    const Dart y = map.alpha(0, x);
    if (y == x)
      refuse("split_face: the face of " + dart_name(d1) + " is open (" + dart_name(x) +
             " is free for alpha_0)");
    if (y == d2 || y == d2_other) {
      e = y;
      break;
    }
    x = map.alpha(1, y);
    if (x == y)
      refuse("split_face: the face of " + dart_name(d1) + " is open (" + dart_name(y) +
             " is free for alpha_1)");
    if (x == d1) break;
  }
  const Dart d1_other = map.alpha(1, d1);
  if (e == kNoDart)
    refuse("split_face: " + dart_name(d2) + " is not in the face of " + dart_name(d1));
  if (e == d1_other || e == d1)
    refuse("split_face: " + dart_name(d1) + " and " + dart_name(d2) +
           " are at the same vertex of the face");
  const Dart e_other = map.alpha(1, e);
  const bool two_sided = n == 3 && !map.is_free(3, d1);

  PositionKeeper positions(map, {d1, e});
  // The new edge: a (beside d1) and a_end (beside e) on the kept side, b and b_end on the other.
  const Dart a = map.add_dart(), a_end = map.add_dart(), b = map.add_dart(), b_end = map.add_dart();
  map.sew(0, a, a_end);
  map.sew(0, b, b_end);
  map.sew(2, a, b);
  if (two_sided) {
    const Dart a3 = map.add_dart(), a3_end = map.add_dart(), b3 = map.add_dart(),
               b3_end = map.add_dart();
    map.sew(0, a3, a3_end);
    map.sew(0, b3, b3_end);
    map.sew(2, a3, b3);
    map.sew(3, a, a3);
    map.sew(3, b, b3);
  }
  map.unsew(1, d1);
  map.unsew(1, e);
  map.sew(1, d1, a);
  map.sew(1, e, a_end);
  map.sew(1, d1_other, b);
  map.sew(1, e_other, b_end);
  positions.restore();
  return {Edge{a}, Face{map.alpha(2, a)}};  // the edge's other side lies in the other face
}

namespace {

/// The loop's darts are in one volume, on edges that two faces of it share, each edge once; marks
/// the loop's edges as seen from inside the volume (alpha_0 and alpha_2 orbits).
void check_and_mark_loop(const GMap& map, std::span<const Dart> loop, DartMarker& on_loop) {
  const OrbitMask volume_mask = cell_mask(3, kVolume);
  const OrbitMask edge_in_volume = alpha_bit(0) | alpha_bit(2);
  for (const Dart d : loop) {
    if (!same_orbit(map, loop[0], d, volume_mask))
      refuse("split_volume: " + dart_name(d) + " is not in the volume of " + dart_name(loop[0]));
    if (map.is_free(2, d))
      refuse("split_volume: the edge of " + dart_name(d) + " lies on one face of the volume only");
    if (on_loop.is_marked(d))
      refuse("split_volume: the edge of " + dart_name(d) + " is given twice");
    foreach_dart_of_orbit(map, d, edge_in_volume, [&](Dart x) { on_loop.mark(x); });
  }
}

/// Region A: the faces of the volume reachable from `start`'s face without crossing the loop.
void mark_region(const GMap& map, Dart start, const DartMarker& on_loop, DartMarker& region) {
  std::vector<Dart> stack{start};
  region.mark(start);
  while (!stack.empty()) {
    const Dart x = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < 3; ++i) {
      if (i == 2 && on_loop.is_marked(x)) continue;
      const Dart y = map.alpha(i, x);
      if (!region.is_marked(y)) {
        region.mark(y);
        stack.push_back(y);
      }
    }
  }
}

/// Per loop edge: x on region A's face; refused when both faces at an edge are on one side.
std::vector<Dart> region_a_sides(const GMap& map, std::span<const Dart> loop,
                                 const DartMarker& region) {
  std::vector<Dart> x_side(loop.size());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Dart d = loop[i], d2 = map.alpha(2, d);
    if (region.is_marked(d) == region.is_marked(d2))
      refuse("split_volume: the loop does not separate the volume (both faces at the edge of " +
             dart_name(d) + " lie on the same side)");
    x_side[i] = region.is_marked(d) ? d : d2;
  }
  return x_side;
}

/// The new face's corners, endpoint 2 i being x_i and 2 i + 1 alpha_0(x_i): for each, the other
/// endpoint at the same vertex of the volume (alpha_1 of the new face joins them). Refused unless
/// the loop is one simple closed cycle.
std::vector<std::size_t> pair_endpoints(const GMap& map, std::span<const Dart> endpoint) {
  const OrbitMask vertex_in_volume = alpha_bit(1) | alpha_bit(2);
  const std::size_t ends = endpoint.size();
  std::vector<std::size_t> partner(ends, ends);
  for (std::size_t p = 0; p < ends; ++p) {
    for (std::size_t q = 0; q < ends; ++q) {
      if (q == p || q / 2 == p / 2 || !same_orbit(map, endpoint[p], endpoint[q], vertex_in_volume))
        continue;
      if (partner[p] != ends)
        refuse(
            "split_volume: the loop is not a simple cycle (more than two of its edges meet at the "
            "vertex of " +
            dart_name(endpoint[p]) + ")");
      partner[p] = q;
    }
    if (partner[p] == ends)
      refuse("split_volume: the loop is not closed (no other loop edge meets the vertex of " +
             dart_name(endpoint[p]) + ")");
  }
  // One cycle, not several: walk it.
  std::size_t visited = 0;
  for (std::size_t p = 0;;) {
    visited += 2;
    p = partner[p ^ 1];
    if (p == 0) break;
    if (visited > ends) break;
  }
  if (visited != ends) refuse("split_volume: the loop's edges form more than one cycle");
  return partner;
}

/// The new face, two sides of 2 k darts (f towards region A, g towards B), sewn in between the
/// faces along the loop; returns f[0].
Dart insert_dividing_face(GMap& map, std::span<const Dart> x_side, std::span<const Dart> y_side,
                          std::span<const Dart> endpoint, std::span<const std::size_t> partner) {
  const std::size_t k = x_side.size();
  PositionKeeper positions(map, {});
  for (const Dart d : endpoint) positions.add(d);
  std::vector<Dart> f(2 * k), g(2 * k);
  for (auto& d : f) d = map.add_dart();
  for (auto& d : g) d = map.add_dart();
  for (std::size_t i = 0; i < k; ++i) {
    map.sew(0, f[2 * i], f[2 * i + 1]);
    map.sew(0, g[2 * i], g[2 * i + 1]);
  }
  for (std::size_t p = 0; p < 2 * k; ++p) {
    if (partner[p] < p) continue;
    map.sew(1, f[p], f[partner[p]]);
    map.sew(1, g[p], g[partner[p]]);
  }
  map.sew(3, f[0], g[0]);
  for (std::size_t i = 0; i < k; ++i) map.unsew(2, x_side[i]);
  for (std::size_t i = 0; i < k; ++i) {
    map.sew(2, x_side[i], f[2 * i]);
    map.sew(2, y_side[i], g[2 * i]);
  }
  positions.restore();
  return f[0];
}

}  // namespace

VolumeCut split_volume(GMap& map, std::span<const Dart> loop) {
  const unsigned n = map.dimension();
  if (n != 3) refuse("split_volume: needs a 3-map, this map has dimension " + std::to_string(n));
  const std::size_t k = loop.size();
  if (k < 2) refuse("split_volume: the loop needs at least 2 edges, got " + std::to_string(k));
  for (const Dart d : loop) check_alive(map, d, "split_volume");
  DartMarker on_loop(map);
  check_and_mark_loop(map, loop, on_loop);
  DartMarker region(map);
  mark_region(map, loop[0], on_loop, region);
  const std::vector<Dart> x_side = region_a_sides(map, loop, region);
  std::vector<Dart> y_side(k), endpoint(2 * k);  // y = alpha_2(x), on region B's face
  for (std::size_t i = 0; i < k; ++i) {
    y_side[i] = map.alpha(2, x_side[i]);
    endpoint[2 * i] = x_side[i];
    endpoint[2 * i + 1] = map.alpha(0, x_side[i]);
  }
  const std::vector<std::size_t> partner = pair_endpoints(map, endpoint);
  const Dart face = insert_dividing_face(map, x_side, y_side, endpoint, partner);
  return {Face{face}, Volume{map.alpha(3, face)}};  // the new face's two sides face the two volumes
}

}  // namespace morphomap
