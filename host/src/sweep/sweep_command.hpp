#pragma once
// `morphomap sweep MODEL --vary inst.param=V1,V2 --out DIR`: many runs of one model, here N at a
// time or as a Slurm job array, with a manifest, a CSV and a contact sheet of the cases; `sweep
// status DIR` and `sweep collect DIR` read a submitted sweep back (docs/design/0021-sweeps.md).

#include <filesystem>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

/// `plugin_dirs`: the main app's --plugins, handed to every case's run.
Subcommand add_sweep_command(CLI::App& app, const std::vector<std::filesystem::path>& plugin_dirs);

}  // namespace morphomap::host
