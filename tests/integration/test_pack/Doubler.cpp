#include "Doubler.generated.hpp"

namespace morphomap_pack_testpack {

class Doubler final : public DoublerBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Doubler::execute(const Params& /*param*/, const Inlets& in, Outlets& out) {
  out.twice = 2 * in.value;
  out.extra_size = static_cast<std::int64_t>(in.extra.size());
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Doubler)
