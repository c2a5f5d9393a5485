#include "Hoarder.generated.hpp"

namespace morphomap_pack_testpack {

class Hoarder final : public HoarderBase {
 public:
  // keeps state between frames on purpose and never saves it: a checkpoint is refused
  static constexpr Persistence persistence_kind = Persistence::undeclared;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  int seen_ = 0;  // kept between frames, and never saved: a checkpoint is refused
};

void Hoarder::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& /*out*/) {
  ++seen_;
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Hoarder)
