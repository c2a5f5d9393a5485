#include "Wave.generated.hpp"

#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap_pack_core {

class Wave final : public WaveBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  void find_sides(float split_y);

  std::vector<glm::vec3> rest_;  // per vertex cell id
  std::vector<float> side_;      // -1 / +1 / 0: which half a vertex belongs to
  TopologyStamp sides_of_;       // the topology side_ was found for
};

void Wave::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto& p = position.column().values();
  const std::size_t cells = gmap().cell_id_capacity(kVertex);
  if (rest_.size() < cells) {
    // new vertex cells (lips of a tear) start where their original was: unsew copied the position
    const std::size_t old = rest_.size();
    rest_.resize(cells);
    side_.resize(cells, 0.0f);
    for (std::size_t c = old; c < cells; ++c) rest_[c] = p[c];
  }
  if (!sides_of_.matches(gmap())) find_sides(static_cast<float>(param.split_y));
  const double t = static_cast<double>(frame().current - frame().first) / frame().rate;
  const double k = 2.0 * M_PI / param.wavelength;
  const double w = 2.0 * M_PI * param.speed;
  const auto opening =
      static_cast<float>(param.opening * static_cast<double>(frame().current - frame().first));
  for (std::size_t c = 0; c < cells; ++c) {
    const glm::vec3 r = rest_[c];
    p[c] = {r.x, r.y + side_[c] * opening,
            static_cast<float>(param.amplitude * std::sin(k * r.x - w * t))};
  }
}

// Each half moves away from the line y = split_y. A vertex on the line follows the edges it still
// has: a lip has neighbours on one side only; an untorn vertex on both, so it stays. Only a tear
// changes that, so it is found again only when the topology changed (a walk over every dart).
void Wave::find_sides(float split_y) {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_cell(gmap(), kVertex, [&](Dart v) {
    const std::uint32_t c = position.slot(v);
    float side = rest_[c].y - split_y;
    if (std::abs(side) < 1e-6f) {
      side = 0.0f;
      foreach_dart_of_cell(gmap(), kVertex, v, [&](Dart d) {
        side += rest_[position.slot(gmap().alpha(0, d))].y - split_y;
      });
    }
    side_[c] = side > 1e-6f ? 1.0f : side < -1e-6f ? -1.0f : 0.0f;
  });
  sides_of_ = TopologyStamp(gmap());
}

void Wave::save_state(StateWriter& archive) const {
  archive.write(rest_);  // the rest pose, taken at the first frame: not recomputable later
  archive.write(side_);
}

void Wave::load_state(StateReader& archive) {
  archive.read(rest_);
  archive.read(side_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Wave)
