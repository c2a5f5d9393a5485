#pragma once
// The subcommands that read a model or the packs without running anything: `validate`, `graph`,
// `components`, `describe`.

#include <filesystem>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

/// `plugin_dirs`: the main app's --plugins, read when a command runs.
std::vector<Subcommand> add_model_commands(CLI::App& app,
                                           const std::vector<std::filesystem::path>& plugin_dirs);

}  // namespace morphomap::host
