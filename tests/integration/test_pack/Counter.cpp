#include "Counter.generated.hpp"

namespace morphomap_pack_testpack {

class Counter final : public CounterBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Counter::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  out.value = frame().current * param.scale;
  out.seen.push_back(frame().current);
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Counter)
