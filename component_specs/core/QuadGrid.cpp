#include "QuadGrid.generated.hpp"

namespace morphomap_pack_core {

class QuadGrid final : public QuadGridBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void QuadGrid::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  QuadGridOptions grid;
  grid.width = static_cast<unsigned>(param.width);
  grid.height = static_cast<unsigned>(param.height);
  const auto size = static_cast<float>(param.cell_size);
  grid.cell_size = {size, size, 0.0f};
  context().set_gmap(make_quad_grid(grid));
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::QuadGrid)
