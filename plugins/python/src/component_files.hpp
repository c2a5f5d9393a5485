#pragma once
// Finding the components written in Python: in each directory of the plugin path, and in its
// python/ folder (where the pack's own are installed), every spec (Foo.xml or Foo.json, the format
// of component_specs/) with a Foo.py beside it.

#include <filesystem>
#include <string>
#include <vector>

#include "morphomap/pack/pack.hpp"

namespace morphomap_python {

struct FoundComponents {
  std::vector<morphomap::ComponentEntry> entries;
  /// One line per spec skipped (malformed, a port type the pack cannot carry, a name already
  /// found earlier on the path), naming its file.
  std::vector<std::string> problems;
};

FoundComponents find_components(const std::vector<std::filesystem::path>& dirs);

}  // namespace morphomap_python
