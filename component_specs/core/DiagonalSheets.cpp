#include "DiagonalSheets.generated.hpp"

#include <cmath>

#include "morphomap/topology/split.hpp"

namespace morphomap_pack_core {

class DiagonalSheets final : public DiagonalSheetsBase {
 public:
  // corner_ is scratch, refilled by every run: a fresh instance behaves the same.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::vector<morphomap::Dart> corner_;  // per hexahedron to cut: its dart at the minimum corner,
                                         // on the x- face, edge along +y
};

void DiagonalSheets::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  out.faces.dimension = kFace;
  out.faces.darts.clear();
  out.volumes.dimension = kVolume;
  out.volumes.darts.clear();
  if (frame().current != param.at_frame) return;
  if (gmap().dimension() != 3)
    throw ComponentError("diagonal sheets cut hexahedra of a 3-map; this map has dimension " +
                         std::to_string(gmap().dimension()));
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto shape = gmap().has_attribute(kVertex, "rest_position")
                   ? gmap().attribute<glm::vec3>(kVertex, "rest_position")
                   : position;
  const OrbitMask in_face = alpha_bit(0) | alpha_bit(1);
  const double h = param.cell_size;
  // The hexahedra whose centre lies on the plane y - z = offset, each by its corner dart.
  corner_.clear();
  foreach_cell(gmap(), kVolume, [&](Dart v) {
    glm::dvec3 lo(1e300), hi(-1e300), centre(0.0);
    std::size_t n = 0;
    foreach_dart_of_cell(gmap(), kVolume, v, [&](Dart x) {
      const glm::dvec3 p(shape[x]);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      centre += p;
      ++n;
    });
    centre /= static_cast<double>(n);
    if (std::abs(centre.y - centre.z - param.offset) > 0.25 * h) return;
    Dart found = kNoDart;
    foreach_dart_of_cell(gmap(), kVolume, v, [&](Dart x) {
      if (found != kNoDart || orbit_size(gmap(), x, in_face) != 8) return;
      const glm::dvec3 p(shape[x]), q(shape[gmap().alpha(0, x)]);
      bool on_min_x = true;
      foreach_dart_of_orbit(gmap(), x, in_face,
                            [&](Dart y) { on_min_x = on_min_x && shape[y].x <= lo.x + 1e-4 * h; });
      if (on_min_x && glm::distance(p, lo) < 1e-4 * h && q.y > p.y + 0.5 * h) found = x;
    });
    if (found == kNoDart)
      throw ComponentError("volume of dart " + std::to_string(v) +
                           " on the cut plane is not an axis-aligned hexahedron");
    corner_.push_back(found);
  });
  auto same_vertex = [&](Dart a, Dart b) {
    return gmap().cell_id(kVertex, a) == gmap().cell_id(kVertex, b);
  };
  // A dart of the volume of `inside` on the edge from the vertex of a to the vertex of b.
  auto edge_dart = [&](Dart inside, Dart a, Dart b) {
    Dart found = kNoDart;
    foreach_dart_of_cell(gmap(), kVolume, inside, [&](Dart x) {
      if (found == kNoDart && same_vertex(x, a) && same_vertex(gmap().alpha(0, x), b)) found = x;
    });
    return found;
  };
  auto a01 = [&](Dart x) { return gmap().alpha(0, gmap().alpha(1, gmap().alpha(0, x))); };
  gmap().enable_cell_ids(kVertex);
  for (const Dart d : corner_) {
    // the x- face's diagonal (v, v3), the z- face's far edge to the x+ face, its diagonal (w, w3)
    const Dart v = d, v3 = a01(d);
    const Dart y = gmap().alpha(1, gmap().alpha(0, gmap().alpha(1, gmap().alpha(2, d))));
    const Dart w = gmap().alpha(2, y), w3 = a01(w);
    try {
      if (edge_dart(v, v, v3) == kNoDart) split_face(gmap(), v, v3);
      if (edge_dart(w, w, w3) == kNoDart) split_face(gmap(), w, w3);
      const Dart loop[4] = {edge_dart(v, v, v3), edge_dart(v, v, w), edge_dart(v, w, w3),
                            edge_dart(v, v3, w3)};
      for (const Dart x : loop)
        if (x == kNoDart)
          throw ComponentError("the hexahedron of dart " + std::to_string(d) +
                               " lost its cut loop");
      out.faces.darts.push_back(split_volume(gmap(), loop).face.dart);
      out.volumes.darts.push_back(gmap().alpha(3, out.faces.darts.back()));
    } catch (const TopologyError& e) {
      throw ComponentError("hexahedron of dart " + std::to_string(d) + ": " + e.what());
    }
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::DiagonalSheets)
