#include "Below.generated.hpp"

namespace morphomap_pack_testpack {

class Below final : public BelowBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Below::execute(const Params& param, const Inlets& in, Outlets& out) {
  out.yes = in.value < param.limit;
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Below)
