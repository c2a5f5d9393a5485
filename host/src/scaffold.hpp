#pragma once
// `morphomap new-component`: a spec and a snippet that build and load as they are.

#include <filesystem>
#include <string>
#include <vector>

#include "subcommand.hpp"

namespace morphomap::host {

struct ScaffoldRequest {
  std::string pack;
  std::string family;
  std::string name;
  std::string format = "xml";  // or "json"
  std::filesystem::path root = ".";
};

/// Throw std::runtime_error unless the name is a pack name (lower_case) or a component name
/// (UpperCamelCase): the names become folders and files.
void check_pack_name(const std::string& pack);
void check_component_name(const std::string& name);

/// Writes root/component_specs/<pack>/<name>.{xml|json,cpp}, and the pack's CMakeLists.txt when
/// it has none (plugins/<pack>/ in a MorphoMap checkout, root/ for a pack of one's own).
/// Never overwrites a file. Returns the files written; throws std::runtime_error with the reason.
std::vector<std::filesystem::path> scaffold_component(const ScaffoldRequest& request);

/// Writes the pack's CMakeLists.txt when it has none: plugins/<pack>/CMakeLists.txt in a MorphoMap
/// checkout, root/CMakeLists.txt (find_package(MorphoMap), morphomap_add_component_pack) else.
void write_pack_cmakelists(const std::filesystem::path& root, const std::string& pack,
                           std::vector<std::filesystem::path>& written);

/// The `new-component` subcommand around scaffold_component.
Subcommand add_new_component_command(CLI::App& app);

}  // namespace morphomap::host
