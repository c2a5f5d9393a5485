#include "component_files.hpp"

#include <algorithm>
#include <map>

#include "morphomap/codegen/spec_reader.hpp"
#include "port_values.hpp"
#include "python_component.hpp"

namespace morphomap_python {

namespace fs = std::filesystem;

namespace {

/// The specs in `dir` that have a .py beside them, sorted (the same one wins every time).
std::vector<fs::path> specs_in(const fs::path& dir) {
  std::vector<fs::path> specs;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return specs;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& p = entry.path();
    if ((p.extension() == ".xml" || p.extension() == ".json") &&
        fs::is_regular_file(fs::path(p).replace_extension(".py"), ec))
      specs.push_back(p);
  }
  std::sort(specs.begin(), specs.end());
  return specs;
}

/// Why the pack cannot host this spec, or "".
std::string unsupported(const morphomap::codegen::SpecFile& found) {
  if (!found.custom_types.empty())
    return "port type '" + found.custom_types.front().name +
           "' is a C++ pack's own; Python components use the built-in port types";
  for (const auto* ports : {&found.spec.inlets, &found.spec.outlets})
    for (const auto& port : *ports)
      if (!supported_port_type(port.type))
        return "port '" + port.name + "' has type '" + port.type + "', not a built-in port type";
  return {};
}

morphomap::ComponentEntry entry_for(const morphomap::ComponentSpec& spec, const fs::path& py) {
  const std::string type = std::string(MORPHOMAP_PACK_NAME) + "." + spec.name;
  return {
      spec,
      [type, py] { return std::unique_ptr<morphomap::Component>(new PythonComponent(type, py)); },
      [outlets = spec.outlets] { return make_slots(outlets); },
      [inlets = spec.inlets] { return make_slots(inlets); }};
}

}  // namespace

FoundComponents find_components(const std::vector<fs::path>& dirs) {
  FoundComponents found;
  std::map<std::string, fs::path> seen;  // component name -> its spec
  for (const auto& dir : dirs) {
    for (const auto& file : specs_in(dir)) {
      morphomap::codegen::SpecFile spec;
      try {
        spec = morphomap::codegen::read_spec_file(file);
      } catch (const std::exception& e) {
        found.problems.push_back(e.what());
        continue;
      }
      if (const std::string why = unsupported(spec); !why.empty()) {
        found.problems.push_back(file.string() + ": " + why);
        continue;
      }
      const auto [it, fresh] = seen.emplace(spec.spec.name, file);
      if (!fresh) {
        found.problems.push_back(file.string() + ": component '" + spec.spec.name +
                                 "' is already given by " + it->second.string());
        continue;
      }
      found.entries.push_back(entry_for(spec.spec, fs::path(file).replace_extension(".py")));
    }
  }
  return found;
}

}  // namespace morphomap_python
