#pragma once
// Walking a line's steps (names and control-flow blocks, process_line/line_compiler.hpp) for what a
// library entry needs to know of them: the instance names they run, the outlets their blocks test,
// and renaming both.

#include <functional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace morphomap::host::library {

/// The block keys whose value is an outlet ("instance.outlet") the block tests.
inline const char* const kConditionKeys[] = {"if", "while", "do_while", "foreach"};
/// The block keys whose value is an array of steps.
inline const char* const kBodyKeys[] = {"then", "else", "test", "do"};

/// The instance names a line runs, with the names its foreach blocks give their element ("as").
std::set<std::string> line_members(const nlohmann::json& steps);

/// Calls `visit(pointer, reference)` for every block condition of the line (pointer into the
/// steps, "/1/if").
void for_each_condition(const nlohmann::json& steps,
                        const std::function<void(const std::string&, const std::string&)>& visit);

/// The instance part of "instance.outlet" ("" when there is no dot).
std::string instance_of(const std::string& reference);

/// `steps` with every instance name, "as" name and condition's instance renamed by `rename`
/// (which returns the name unchanged when it is not to be renamed).
nlohmann::json rename_in_steps(const nlohmann::json& steps,
                               const std::function<std::string(const std::string&)>& rename);

}  // namespace morphomap::host::library
