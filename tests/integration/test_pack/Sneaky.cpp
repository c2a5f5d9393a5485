#include "Sneaky.generated.hpp"

namespace morphomap_pack_testpack {

class Sneaky final : public SneakyBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Sneaky::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& /*out*/) {
  (void)context().gmap();
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Sneaky)
