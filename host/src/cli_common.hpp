#pragma once
// What the command's subcommands share: the exit codes, loading the packs from the plugin path,
// and turning the engine's exceptions into a message and an exit code.

#include <filesystem>
#include <functional>
#include <vector>

#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {

/// The command's exit codes (README: "Exit codes").
enum ExitCode {
  kOk = 0,
  kUsage = 1,
  kBadModel = 2,
  kBadInput = 3,
  kComponentFailed = 4,
  kCheckpoint = 5
};

/// Every pack on the search path (--plugins first); each refused file is said on stderr unless
/// `quiet`.
PackRegistry load_packs(const std::vector<std::filesystem::path>& plugin_dirs, bool quiet);

/// Runs `body`; a model, run, checkpoint or other error is printed as "morphomap: ..." and
/// becomes its exit code.
int with_exit_codes(const std::function<int()>& body);

}  // namespace morphomap::host
