#pragma once
// The cases of a sweep: each a set of parameter overrides (instance.param = value, given to the
// run as --set), from --vary lists (their cartesian product), --seeds or a --cases file.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace morphomap::host::sweep {

/// A malformed --vary, --seeds or --cases; the message names the argument or file.
class SweepUsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// instance.param and its value as --set takes it.
using ParamSetting = std::pair<std::string, std::string>;

struct SweepCase {
  std::vector<ParamSetting> params;  // in the order the parameters were named
};

/// One --vary: "sense.threshold=1.03,1.06,1.10" -> {"sense.threshold", {"1.03", "1.06", "1.10"}}.
struct VariedParam {
  std::string name;
  std::vector<std::string> values;
};
VariedParam parse_vary(const std::string& text);

/// Every combination of the values, the first parameter varying slowest; `seeds` > 0 adds
/// seed_param = 1..seeds as the fastest-varying parameter.
std::vector<SweepCase> cartesian_cases(const std::vector<VariedParam>& varied, int seeds,
                                       const std::string& seed_param);

/// A JSON array of objects, each one case: {"sense.threshold": 1.03, "plate.width": 16}. Numbers
/// and booleans are written as JSON writes them, strings as they are.
std::vector<SweepCase> cases_from_file(const std::filesystem::path& file);

/// "sense.threshold=1.03 plate.width=16": how a case is named in a label or a progress line.
std::string case_label(const SweepCase& c);

}  // namespace morphomap::host::sweep
