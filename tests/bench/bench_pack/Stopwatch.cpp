#include "Stopwatch.generated.hpp"

#include <chrono>

namespace morphomap_pack_bench {

class Stopwatch final : public StopwatchBase {
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

void Stopwatch::execute(const Params& /*param*/, const Inlets& /*in*/, Outlets& out) {
  // A mark between two steps of a line: the benchmark subtracts consecutive marks to time the
  // components between them through the real engine, which itself only times whole lines.
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace morphomap_pack_bench

MORPHOMAP_COMPONENT(morphomap_pack_bench::Stopwatch)
