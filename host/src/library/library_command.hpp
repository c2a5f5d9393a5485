#pragma once
// `morphomap library save|list|show|diff|insert|export|import`: the library of process lines and
// models (library_store.hpp), and `--library FILE` for every command, which also makes the
// model loader resolve lines given as "ENTRY@VERSION" (line_references.hpp).

#include <filesystem>
#include <functional>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

/// Where the library is, once the command line is parsed: --library, else MORPHOMAP_LIBRARY, else
/// the default (library_store.hpp).
using LibraryFile = std::function<std::filesystem::path()>;

/// Adds `--library FILE` to `app` and makes every model loaded from now on resolve its
/// "ENTRY@VERSION" lines in that library.
LibraryFile add_library_option(CLI::App& app);

Subcommand add_library_command(CLI::App& app, const std::vector<std::filesystem::path>& plugin_dirs,
                               LibraryFile library_file);

}  // namespace morphomap::host
