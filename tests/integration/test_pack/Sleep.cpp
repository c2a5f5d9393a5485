#include "Sleep.generated.hpp"

#include <chrono>
#include <thread>

namespace morphomap_pack_testpack {

class Sleep final : public SleepBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Sleep::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  // Slows a run down so that a test can kill it between two checkpoints.
  std::this_thread::sleep_for(std::chrono::milliseconds(param.ms));
}

}  // namespace morphomap_pack_testpack

MORPHOMAP_COMPONENT(morphomap_pack_testpack::Sleep)
