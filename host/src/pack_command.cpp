#include "pack_command.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "cli_common.hpp"
#include "pack_build.hpp"
#include "scaffold.hpp"

namespace morphomap::host {

namespace fs = std::filesystem;

namespace {

struct PackArgs {
  ScaffoldRequest scaffold{.pack = "", .family = "sensor", .name = "Probe"};
  fs::path dir, build_dir;
  bool json = false, verbose = false;
};

/// The pack a CMakeLists.txt adds, or "" when it calls no morphomap_add_component_pack.
std::string pack_of(const fs::path& cmakelists) {
  std::ifstream in(cmakelists);
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex call(R"(morphomap_add_component_pack\s*\(\s*([A-Za-z0-9_]+))");
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, call) ? m[1].str() : "";
}

int run_new(PackArgs& a) {
  const fs::path cmake = a.dir / "CMakeLists.txt";
  if (fs::exists(cmake)) {
    const std::string other = pack_of(cmake);
    if (other != a.scaffold.pack) {
      std::cerr << "morphomap pack new: " << cmake.string()
                << (other.empty() ? " exists and builds no pack"
                                  : " exists and builds the pack '" + other + "'")
                << ", not '" << a.scaffold.pack << "'; nothing was written\n";
      return kUsage;
    }
  }
  a.scaffold.root = a.dir;
  try {
    for (const auto& f : scaffold_component(a.scaffold))
      std::cout << "wrote " << f.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "morphomap pack new: " << e.what() << "\n";
    return kUsage;
  }
  std::cout << "next: morphomap pack build " << a.dir.string() << "\n";
  return kOk;
}

void print_result(const PackBuildResult& r, bool as_json) {
  if (as_json) {
    std::cout << diagnostics_json(r.diagnostics) << "\n";
  } else {
    for (const auto& d : r.diagnostics) std::cout << format_diagnostic(d) << "\n";
  }
  for (const auto& lib : r.libraries)
    std::cerr << "morphomap pack build: wrote " << lib.string() << "\n";
  if (r.ok) return;
  std::cerr << "morphomap pack build: " << r.failure
            << "; no pack library is left in the build dir";
  // a link error (or any other the parser does not know) is in the output only
  const bool said = std::any_of(r.diagnostics.begin(), r.diagnostics.end(),
                                [](const BuildDiagnostic& d) { return d.severity == "error"; });
  if (!said) std::cerr << "; what CMake printed:\n" << r.output;
  std::cerr << "\n";
}

int run_build(const PackArgs& a) {
  if (!fs::exists(a.dir / "CMakeLists.txt")) {
    std::cerr << "morphomap pack build: " << (a.dir / "CMakeLists.txt").string()
              << " does not exist: not a pack folder (morphomap pack new DIR --pack P makes one)\n";
    return kUsage;
  }
  try {
    const auto result =
        build_pack({fs::absolute(a.dir).lexically_normal(),
                    a.build_dir.empty() ? fs::path() : fs::absolute(a.build_dir), a.verbose});
    print_result(result, a.json);
    return result.ok ? kOk : kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "morphomap pack build: " << e.what() << "\n";
    return kUsage;
  }
}

}  // namespace

Subcommand add_pack_command(CLI::App& app) {
  auto a = std::make_shared<PackArgs>();
  auto* pack = app.add_subcommand("pack", "write and build a pack of components of your own");
  pack->require_subcommand(1);
  auto* make = pack->add_subcommand("new", "write a pack folder with one component that builds");
  make->add_option("DIR", a->dir, "the pack folder (made when missing)")->required();
  make->add_option("--pack", a->scaffold.pack, "the pack (lower case)")->required();
  make->add_option("--component", a->scaffold.name, "its first component")->capture_default_str();
  make->add_option("--family", a->scaffold.family, "the component's family")->capture_default_str();
  make->add_option("--format", a->scaffold.format, "xml or json")->capture_default_str();
  auto* build = pack->add_subcommand("build", "configure and build a pack folder with CMake");
  build->add_option("DIR", a->dir, "the pack folder")->required();
  build->add_option("--build-dir", a->build_dir, "where to build (default: DIR/build)");
  build->add_flag("--json", a->json, "the problems as a JSON list on stdout");
  build->add_flag("--verbose", a->verbose, "CMake's and the compiler's output on stderr as well");
  return {pack, [a, make] { return *make ? run_new(*a) : run_build(*a); }};
}

}  // namespace morphomap::host
