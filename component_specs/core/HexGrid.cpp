#include "HexGrid.generated.hpp"

namespace morphomap_pack_core {

class HexGrid final : public HexGridBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void HexGrid::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  HexGridOptions grid;
  grid.width = static_cast<unsigned>(param.width);
  grid.height = static_cast<unsigned>(param.height);
  grid.depth = static_cast<unsigned>(param.depth);
  grid.origin = param.origin;
  grid.cell_size = glm::vec3(static_cast<float>(param.cell_size));
  try {
    context().set_gmap(make_hex_grid(grid));
  } catch (const std::length_error& e) {
    throw ComponentError(std::string(e.what()) + ": lower width, height or depth");
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::HexGrid)
