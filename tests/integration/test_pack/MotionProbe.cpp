#include "MotionProbe.generated.hpp"

namespace morphomap_pack_testpack {

class MotionProbe final : public MotionProbeBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void MotionProbe::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& out) {
  out.points = motion().points();
  out.x0 = motion().frame(static_cast<std::uint32_t>(frame().current))[0].x;
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::MotionProbe)
