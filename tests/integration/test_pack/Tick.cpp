#include "Tick.generated.hpp"

namespace morphomap_pack_testpack {

class Tick final : public TickBase {
 public:
  // keeps state between frames on purpose and never saves it: a checkpoint is refused
  static constexpr Persistence persistence_kind = Persistence::undeclared;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  long long frame_ = -1;
};

void Tick::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& out) {
  if (frame().current != frame_) {
    frame_ = frame().current;
    out.count = 0;
  }
  ++out.count;
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Tick)
