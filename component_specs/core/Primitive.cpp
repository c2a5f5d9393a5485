#include "Primitive.generated.hpp"

#include "morphomap/component/primitive_shape.hpp"

namespace morphomap_pack_core {

class Primitive final : public PrimitiveBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Primitive::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  context().set_gmap(make_primitive_shape(param));
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::Primitive)
