// libFuzzer's entry: one target per executable (MORPHOMAP_FUZZ_TARGET_NAME), every input through
// it; an exception that is not the target's documented refusal aborts, which libFuzzer reports as
// a crash and keeps the input.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>

#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphomap::fuzz;
  static const TargetFunction& target = targets().at(MORPHOMAP_FUZZ_TARGET_NAME);
  try {
    target(Bytes(data, size));
  } catch (const ContractBroken& e) {
    std::fprintf(stderr, "MorphoMap fuzz %s: contract broken: %s\n", MORPHOMAP_FUZZ_TARGET_NAME,
                 e.what());
    std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "MorphoMap fuzz %s: undocumented exception %s: %s\n",
                 MORPHOMAP_FUZZ_TARGET_NAME, typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
