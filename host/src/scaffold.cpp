#include "scaffold.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <stdexcept>

#include "morphomap/component/spec.hpp"

namespace morphomap::host {

namespace fs = std::filesystem;

namespace {

void write_new(const fs::path& file, const std::string& text, std::vector<fs::path>& written) {
  if (fs::exists(file))
    throw std::runtime_error(file.string() + " exists already; nothing was written over it");
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + file.string());
  written.push_back(file);
}

std::string spec_text(const ScaffoldRequest& r) {
  const std::string doc = "TODO: one sentence on what " + r.name + " does.";
  std::string spec;
  if (r.format == "xml") {
    spec = "<component name=\"" + r.name + "\" family=\"" + r.family + "\">\n  <doc>" + doc +
           "</doc>\n  <param name=\"gain\" type=\"real\" default=\"1\" min=\"0\" doc=\"an example "
           "parameter\"/>\n"
           "  <outlet name=\"count\" type=\"int\" doc=\"an example outlet: darts in the map\"/>\n"
           "  <state reads=\"gmap frame\"/>\n</component>\n";
  } else {
    spec = "{\n  \"component\": \"" + r.name + "\",\n  \"family\": \"" + r.family +
           "\",\n  \"doc\": \"" + doc +
           "\",\n  \"params\": [\n    { \"name\": \"gain\", \"type\": \"real\", \"default\": 1.0, "
           "\"min\": 0, \"doc\": "
           "\"an example parameter\" }\n  ],\n  \"outlets\": [\n    { \"name\": \"count\", "
           "\"type\": \"int\", \"doc\": "
           "\"an example outlet: darts in the map\" }\n  ],\n  \"state\": { \"reads\": [\"gmap\", "
           "\"frame\"] }\n}\n";
  }
  return spec;
}

std::string snippet_text(const ScaffoldRequest& r) {
  // The snippet is an ordinary C++ file (docs/components/writing-a-component.md); @Name@ and @ns@
  // are replaced below.
  std::string snippet =
      R"(// @Name@: compiled as written. @Name@.generated.hpp, rebuilt from the spec on every build,
// gives @Name@Base: Params, Inlets and Outlets typed from the spec, and accessors for the state
// the spec declares (here gmap() and frame()), plus context() for everything else.
#include "@Name@.generated.hpp"

namespace @ns@ {

class @Name@ final : public @Name@Base {
  // Members go here, as in any class. A class with members either declares
  //   static constexpr Persistence persistence_kind = Persistence::stateless;  // and says why
  // or defines save_state(StateWriter&) const and load_state(StateReader&), for checkpoints.
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
};

// Called once per step.
void @Name@::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  out.count = static_cast<std::int64_t>(static_cast<double>(gmap().dart_count()) * param.gain);
}

}  // namespace @ns@

MORPHOMAP_COMPONENT(@ns@::@Name@)
)";
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"@Name@", r.name},
        std::pair<std::string, std::string>{"@ns@", "morphomap_pack_" + r.pack}})
    for (auto at = snippet.find(key); at != std::string::npos;
         at = snippet.find(key, at + value.size()))
      snippet.replace(at, key.size(), value);

  return snippet;
}

}  // namespace

void write_pack_cmakelists(const fs::path& root, const std::string& pack,
                           std::vector<fs::path>& written) {
  const std::string glob =
      "file(GLOB specs CONFIGURE_DEPENDS\n  \"${SPECS_DIR}/*.xml\" \"${SPECS_DIR}/*.json\")\n"
      "morphomap_add_component_pack(" +
      pack + " VERSION 0.1.0 SPECS ${specs})\n";
  if (fs::is_directory(root / "plugins") && fs::is_directory(root / "sdk")) {
    const fs::path cmake = root / "plugins" / pack / "CMakeLists.txt";
    if (!fs::exists(cmake))
      write_new(cmake,
                "# The " + pack + " pack: its components are specs + snippets in component_specs/" +
                    pack + "/.\nset(SPECS_DIR \"${PROJECT_SOURCE_DIR}/component_specs/" + pack +
                    "\")\n" + glob,
                written);
    return;
  }
  const fs::path cmake = root / "CMakeLists.txt";
  if (!fs::exists(cmake))
    write_new(cmake,
              "# The " + pack +
                  " pack, built against an installed MorphoMap.\ncmake_minimum_required(VERSION "
                  "3.25)\nproject(" +
                  pack +
                  "_pack LANGUAGES CXX)\nset(CMAKE_CXX_STANDARD 20)\n"
                  "set(CMAKE_CXX_STANDARD_REQUIRED ON)\nfind_package(MorphoMap REQUIRED)\n"
                  "set(SPECS_DIR \"${CMAKE_CURRENT_SOURCE_DIR}/component_specs/" +
                  pack + "\")\n" + glob,
              written);
}

void check_pack_name(const std::string& pack) {
  if (!std::regex_match(pack, std::regex("[a-z][a-z0-9_]*")))
    throw std::runtime_error("pack name '" + pack +
                             "': lower case letters, digits and _, starting with a letter");
}

void check_component_name(const std::string& name) {
  if (!std::regex_match(name, std::regex("[A-Z][A-Za-z0-9]*")))
    throw std::runtime_error("component name '" + name + "': an UpperCamelCase identifier");
}

std::vector<fs::path> scaffold_component(const ScaffoldRequest& r) {
  check_pack_name(r.pack);
  check_component_name(r.name);
  if (!family_from_string(r.family))
    throw std::runtime_error(
        "family '" + r.family +
        "': one of sensor, global_clusterer, local_clusterer, cell_selector, topological_modifier, "
        "animator, control_flow, io");
  if (r.format != "xml" && r.format != "json")
    throw std::runtime_error("format '" + r.format + "': xml or json");

  const fs::path specs = r.root / "component_specs" / r.pack;
  // The first checks above are all done before anything is written: a refused request writes
  // nothing.
  for (const auto& f : {specs / (r.name + "." + r.format), specs / (r.name + ".cpp")})
    if (fs::exists(f))
      throw std::runtime_error(f.string() + " exists already; nothing was written");

  const std::string spec = spec_text(r), snippet = snippet_text(r);
  std::vector<fs::path> written;
  write_new(specs / (r.name + "." + r.format), spec, written);
  write_new(specs / (r.name + ".cpp"), snippet, written);

  write_pack_cmakelists(r.root, r.pack, written);
  return written;
}

Subcommand add_new_component_command(CLI::App& app) {
  auto request = std::make_shared<ScaffoldRequest>();
  auto* cmd =
      app.add_subcommand("new-component", "write a spec and a snippet that build and load at once");
  cmd->add_option("--pack", request->pack, "the pack (lower case)")->required();
  cmd->add_option("--family", request->family, "sensor, global_clusterer, ..., io")->required();
  cmd->add_option("--name", request->name, "the component (UpperCamelCase)")->required();
  cmd->add_option("--format", request->format, "xml or json")->capture_default_str();
  cmd->add_option("--root", request->root, "the project root (default: here)");
  return {cmd, [request] {
            try {
              for (const auto& f : scaffold_component(*request))
                std::cout << "wrote " << f.string() << "\n";
              std::cout << "build the pack, then: morphomap describe " << request->pack << "."
                        << request->name << "\n";
              return 0;
            } catch (const std::exception& e) {
              std::cerr << "morphomap new-component: " << e.what() << "\n";
              return 1;
            }
          }};
}

}  // namespace morphomap::host
