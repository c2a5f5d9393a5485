#pragma once
// `morphomap pack build`: configure and build a pack folder with CMake against the SDK this host
// was installed with and the compiler it was built with, and read the problems out of the output.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "build_diagnostics.hpp"

namespace morphomap::host {

struct PackBuildRequest {
  std::filesystem::path pack_dir;
  std::filesystem::path build_dir;  // empty: pack_dir/build
  bool echo = false;                // copy CMake's and the compiler's output to stderr as it comes
};

struct PackBuildResult {
  bool ok = false;                               // the pack library was written
  std::vector<std::filesystem::path> libraries;  // the build dir's morphomap_pack_*.so after it
  std::vector<BuildDiagnostic> diagnostics;
  std::string failure;  // why it failed, when no diagnostic says it (or in addition)
  std::string output;   // everything CMake and the compiler printed
};

/// Where MorphoMapConfig.cmake is for the host running now: `-DMorphoMap_DIR` for the pack's
/// configure step, or nothing when the environment's CMAKE_PREFIX_PATH is to find it. Throws
/// std::runtime_error saying what to do when neither the install nor the environment has one.
std::optional<std::filesystem::path> morphomap_config_dir();

/// Configures (when needed) and builds the pack. Before it returns a failure, every
/// morphomap_pack_* library in the build dir is removed: an old build can never be loaded as if
/// it were the new one.
PackBuildResult build_pack(const PackBuildRequest& request);

}  // namespace morphomap::host
