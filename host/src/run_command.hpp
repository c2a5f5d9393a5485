#pragma once
// `morphomap run MODEL`: a model frame by frame, with overrides, checkpoints and resume, and the
// pictures as the run goes.

#include <filesystem>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

/// `plugin_dirs`: the main app's --plugins, read when the command runs.
Subcommand add_run_command(CLI::App& app, const std::vector<std::filesystem::path>& plugin_dirs);

}  // namespace morphomap::host
