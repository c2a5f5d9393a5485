#include <cmath>

#include "components.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::core {

ComponentSpec Wave::spec() {
  return ComponentSpecBuilder("Wave", Family::animator)
      .doc("Moves every vertex of the map from its rest position (taken at the first frame): a wave "
           "travelling along x on z, and the two halves on each side of y = split_y drawn apart: once torn, the "
           "lips separate.")
      .param_real("amplitude", 0.5, 0.0, {}, "height of the wave")
      .param_real("wavelength", 8.0, 1e-6, {}, "in units of length")
      .param_real("speed", 0.25, {}, {}, "wavelengths per second")
      .param_real("opening", 0.05, 0.0, {}, "how far each half moves per frame, along y, away from split_y")
      .param_real("split_y", 0.0, {}, {}, "the y of the line the two halves move away from")
      .reads(kStateGMap | kStateFrame)
      .writes(kStateGeometry);
}

void Wave::process(Context& context) {
  GMap& m = context.gmap();
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto& p = position.column().values();
  const std::size_t cells = m.cell_id_capacity(kVertex);
  if (rest_.size() < cells) {
    // new vertex cells (lips of a tear) start where their original was, as copied by unsew
    const std::size_t old = rest_.size();
    rest_.resize(cells);
    side_.resize(cells, 0.0f);
    for (std::size_t c = old; c < cells; ++c) rest_[c] = p[c];
  }
  // Each half of the cloth moves away from the line y = split_y. A vertex on the line follows the
  // edges it still has: a lip has neighbours on one side only; an untorn vertex on both (it stays).
  const auto split_y = static_cast<float>(context.param_real("split_y"));
  foreach_cell(m, kVertex, [&](Dart v) {
    const std::uint32_t c = position.slot(v);
    float side = rest_[c].y - split_y;
    if (std::abs(side) < 1e-6f) {
      side = 0.0f;
      foreach_dart_of_cell(m, kVertex, v, [&](Dart d) { side += rest_[position.slot(m.alpha(0, d))].y - split_y; });
    }
    side_[c] = side > 1e-6f ? 1.0f : side < -1e-6f ? -1.0f : 0.0f;
  });
  const double t = static_cast<double>(context.frame().current - context.frame().first) / context.frame().rate;
  const double k = 2.0 * M_PI / context.param_real("wavelength");
  const double w = 2.0 * M_PI * context.param_real("speed");
  const auto amplitude = context.param_real("amplitude");
  const auto opening = static_cast<float>(context.param_real("opening") * static_cast<double>(context.frame().current -
                                                                                              context.frame().first));
  for (std::size_t c = 0; c < cells; ++c) {
    const glm::vec3 r = rest_[c];
    p[c] = {r.x, r.y + side_[c] * opening, static_cast<float>(amplitude * std::sin(k * r.x - w * t))};
  }
}

}  // namespace morphomap::core
