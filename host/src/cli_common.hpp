#pragma once
// What the command's subcommands share: the exit codes, loading the packs from the plugin path,
// and turning the engine's exceptions into a message and an exit code.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "exit_codes.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {

/// Every pack on the search path (--plugins first); each refused file is said on stderr unless
/// `quiet`.
PackRegistry load_packs(const std::vector<std::filesystem::path>& plugin_dirs, bool quiet);

/// --set instance.param=VALUE and --input NAME=FILE, as the commands that load a model take them.
struct OverrideArgs {
  std::vector<std::string> sets, inputs;
  bool empty() const { return sets.empty() && inputs.empty(); }
};
void add_override_options(CLI::App& cmd, OverrideArgs& args);
/// False (and said why on stderr) when one is malformed.
bool parse_overrides(const OverrideArgs& args, ParamOverrides& overrides, InputOverrides& inputs);

/// Runs `body`; a model, run, checkpoint or other error is printed as "morphomap: ..." and
/// becomes its exit code.
int with_exit_codes(const std::function<int()>& body);

}  // namespace morphomap::host
