#pragma once
// `morphomap studio [MODEL]`: the studio's server (docs/studio.md, "Server and protocol").

#include <filesystem>
#include <vector>

#include "library/library_command.hpp"
#include "subcommand.hpp"

namespace morphomap::host {

/// `plugin_dirs`: the main app's --plugins, read when the command runs; `library_file`: the
/// library the library pane and the drafts use.
Subcommand add_studio_command(CLI::App& app, const std::vector<std::filesystem::path>& plugin_dirs,
                              LibraryFile library_file);

}  // namespace morphomap::host
