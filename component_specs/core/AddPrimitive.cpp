#include "AddPrimitive.generated.hpp"

#include "morphomap/component/primitive_shape.hpp"
#include "morphomap/topology/append.hpp"

namespace morphomap_pack_core {

class AddPrimitive final : public AddPrimitiveBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void AddPrimitive::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  // Builds the shape, then appends it to the map there is (or starts the map with it).
  GMap shape = make_primitive_shape(param);
  auto& current = context().state().gmap;
  if (!current) {
    context().set_gmap(std::move(shape));
    return;
  }
  if (current->dimension() != shape.dimension())
    throw ComponentError("the map is a " + std::to_string(current->dimension()) + "-map but this " +
                         primitive_shape_name(param.shape) + " is a " +
                         std::to_string(shape.dimension()) + "-map: set volume to " +
                         (current->dimension() == 3 ? "true" : "false"));
  append_map(*current, shape);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::AddPrimitive)
