#include "FramePeriod.generated.hpp"

namespace morphomap_pack_core {

class FramePeriod final : public FramePeriodBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void FramePeriod::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const long long since = frame().current - frame().first;
  out.now = frame().current == frame().last || (since >= 0 && since % param.period == 0);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::FramePeriod)
