#pragma once
// The contract every fuzz target checks (docs/design/0024-fuzzing.md): an entry point given any
// bytes either returns a value that passes its own validation (Verdict::accepted) or throws its
// documented error type with a message (Verdict::refused). Anything else is a finding: a crash,
// a sanitizer report, a hang, a leak, another exception type, or a value that fails validation
// (ContractBroken). The same target functions run under libFuzzer (fuzz_main.cpp) and in the
// ordinary test suite on every kept regression input (regression_test.cpp).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <stdexcept>
#include <string>

namespace morphomap::fuzz {

enum class Verdict { accepted, refused };

/// A value the entry point returned that fails its own validation, or an error without a message.
class ContractBroken : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

using Bytes = std::span<const std::uint8_t>;
using TargetFunction = std::function<Verdict(Bytes)>;

/// Every target linked into this executable, by name (the folder names under corpus/).
std::map<std::string, TargetFunction>& targets();

struct RegisterTarget {
  RegisterTarget(const std::string& name, TargetFunction f) { targets()[name] = std::move(f); }
};

/// Runs `call` (which returns after validating what it got); the documented error `E` with a
/// message is a refusal, `E` without one breaks the contract, any other exception propagates.
template <class E, class F>
Verdict refused_on(F&& call) {
  try {
    call();
    return Verdict::accepted;
  } catch (const E& e) {
    if (std::string(e.what()).empty()) throw ContractBroken("a refusal without a message");
    return Verdict::refused;
  }
}

/// Throws ContractBroken with `what` unless `holds`.
inline void require(bool holds, const std::string& what) {
  if (!holds) throw ContractBroken(what);
}

/// A folder of this process's own for the targets that read files (removed at exit).
const std::filesystem::path& scratch_dir();
/// Writes `bytes` to scratch_dir() / name and returns the path.
std::filesystem::path write_scratch(const std::string& name, Bytes bytes);

std::string as_text(Bytes bytes);

}  // namespace morphomap::fuzz

#define MORPHOMAP_FUZZ_CONCAT2(a, b) a##b
#define MORPHOMAP_FUZZ_CONCAT(a, b) MORPHOMAP_FUZZ_CONCAT2(a, b)
/// MORPHOMAP_FUZZ_TARGET(pc2, [](Bytes b) { ... return Verdict::...; });
#define MORPHOMAP_FUZZ_TARGET(name, ...)                                                    \
  static const ::morphomap::fuzz::RegisterTarget MORPHOMAP_FUZZ_CONCAT(fuzz_target_, name)( \
      #name, __VA_ARGS__)
