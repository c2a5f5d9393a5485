#pragma once
// `morphomap library save|list|show|diff|insert|export|import`: the library of process lines and
// models (library_store.hpp), and `--library FILE` for every command, which also makes the
// model loader resolve lines given as "ENTRY@VERSION" (line_references.hpp).

#include <filesystem>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

Subcommand add_library_command(CLI::App& app,
                               const std::vector<std::filesystem::path>& plugin_dirs);

}  // namespace morphomap::host
