#include "Collect.generated.hpp"

namespace morphomap_pack_testpack {

class Collect final : public CollectBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Collect::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.all.push_back(in.value);
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Collect)
