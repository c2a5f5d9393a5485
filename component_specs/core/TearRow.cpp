#include "TearRow.generated.hpp"

namespace morphomap_pack_core {

class TearRow final : public TearRowBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  long long torn_ = 0;  // edges torn so far, from x = 0
};

void TearRow::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  out.torn.clear();
  if (frame().current < param.start_frame) return;
  const auto quads = static_cast<long long>(gmap().capacity() / 8);
  if ((param.row + 2) * param.grid_width > quads)
    throw ComponentError("row " + std::to_string(param.row) + " has no row above it in a grid of " +
                         std::to_string(quads) + " quads that is " +
                         std::to_string(param.grid_width) + " wide");
  // a count outside the row comes from a checkpoint of another model (or a damaged one)
  if (torn_ < 0 || torn_ > param.grid_width)
    throw ComponentError(
        "the state says " + std::to_string(torn_) + " edges are torn, outside 0 to the row's " +
        std::to_string(param.grid_width) + ": a checkpoint of another model or a damaged one");
  const auto target = std::min<long long>(param.grid_width, torn_ + param.edges_per_frame);
  for (; torn_ < target; ++torn_) {
    const auto top_edge =
        static_cast<Dart>(8 * (param.row * param.grid_width + torn_) + 4);  // edge 2 of the quad
    if (gmap().is_free(2, top_edge)) continue;
    gmap().unsew(2, top_edge);
    out.torn.push_back(top_edge);
  }
}

void TearRow::save_state(StateWriter& archive) const {
  archive.write(torn_);
}

void TearRow::load_state(StateReader& archive) {
  archive.read(torn_);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::TearRow)
