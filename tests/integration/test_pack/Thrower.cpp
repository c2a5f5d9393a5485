#include "Thrower.generated.hpp"

#include <stdexcept>

namespace morphomap_pack_testpack {

class Thrower final : public ThrowerBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Thrower::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  if (frame().current == param.at) throw std::runtime_error("deliberate failure");
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Thrower)
