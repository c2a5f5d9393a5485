#pragma once
// `morphomap motion info|convert` and `morphomap simulate`: point caches and the mass-interaction
// simulator from the command line.

#include "subcommand.hpp"

namespace morphomap::host {

/// `motion info FILE [--json]` and `motion convert IN OUT`.
Subcommand add_motion_command(CLI::App& app);
/// `simulate SCENE.json -o OUT [--frames N]`.
Subcommand add_simulate_command(CLI::App& app);

}  // namespace morphomap::host
