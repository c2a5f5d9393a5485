#pragma once
// `morphomap pack new DIR --pack P` (a pack folder that builds at once) and `morphomap pack build
// DIR [--json]` (pack_build.hpp).

#include "subcommand.hpp"

namespace morphomap::host {

Subcommand add_pack_command(CLI::App& app);

}  // namespace morphomap::host
