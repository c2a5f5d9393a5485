// morphomap-codegen: component specs (XML or JSON) + snippets -> C++.
//
//   morphomap-codegen component SPEC --pack NAME --out-dir DIR
//   morphomap-codegen snippet FILE --component NAME [--stamp FILE]
//   morphomap-codegen pack --name NAME --version V --out FILE SPEC...
//   morphomap-codegen check SPEC...
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "morphomap/codegen/generator.hpp"
#include "morphomap/codegen/spec_reader.hpp"
#include "morphomap/version.hpp"

int main(int argc, char** argv) {
  using namespace morphomap::codegen;
  CLI::App app{"morphomap-codegen: component specs (XML or JSON) and snippets to C++"};
  app.set_version_flag("--version", std::string("morphomap-codegen ") + morphomap::kVersionString);
  app.require_subcommand(1);

  std::filesystem::path spec_file, snippet_file, out_dir, out_file;
  std::string pack, version = "0.0.0";
  std::vector<std::filesystem::path> specs;

  auto* component = app.add_subcommand(
      "component", "generate <Name>.generated.hpp/.cpp (the base class) for one spec");
  component->add_option("spec", spec_file, "the spec (.xml or .json)")
      ->required()
      ->check(CLI::ExistingFile);
  component->add_option("--pack", pack, "the pack the component belongs to")->required();
  component->add_option("--out-dir", out_dir, "where to write the generated files")->required();

  std::string component_name;
  std::filesystem::path stamp;
  auto* snippet_cmd = app.add_subcommand(
      "snippet", "check that a snippet is in the current form (refuses the old one)");
  snippet_cmd->add_option("file", snippet_file, "the snippet (.cpp)")
      ->required()
      ->check(CLI::ExistingFile);
  snippet_cmd->add_option("--component", component_name,
                          "the component it defines (default: the file's stem)");
  snippet_cmd->add_option("--stamp", stamp, "a file to write once the snippet is checked");

  auto* pack_cmd = app.add_subcommand("pack", "generate the registration unit of a pack");
  pack_cmd->add_option("--name", pack, "the pack name")->required();
  pack_cmd->add_option("--version", version, "the pack version");
  pack_cmd->add_option("--out", out_file, "the file to write")->required();
  pack_cmd->add_option("specs", specs, "the pack's specs")->check(CLI::ExistingFile);

  auto* check = app.add_subcommand("check", "only read and check specs");
  check->add_option("specs", specs, "specs to check")->required()->check(CLI::ExistingFile);

  CLI11_PARSE(app, argc, argv);
  try {
    if (*component) {
      const SpecFile spec = read_spec_file(spec_file);
      if (spec.spec.name != spec_file.stem().string())
        throw SpecError(spec_file.string(), "1",
                        "the component is named '" + spec.spec.name + "' but its file '" +
                            spec_file.filename().string() + "': name the file " + spec.spec.name +
                            spec_file.extension().string());
      const GeneratedComponent g = generate_component(spec, pack);
      write_if_changed(out_dir / (spec.spec.name + ".generated.hpp"), g.header);
      write_if_changed(out_dir / (spec.spec.name + ".generated.cpp"), g.source);
    } else if (*snippet_cmd) {
      check_snippet(snippet_file,
                    component_name.empty() ? snippet_file.stem().string() : component_name);
      if (!stamp.empty()) {
        std::filesystem::create_directories(stamp.parent_path());
        std::ofstream(stamp) << "checked\n";  // always rewritten: its time says when
      }
    } else if (*pack_cmd) {
      std::vector<SpecFile> all;
      for (const auto& s : specs) all.push_back(read_spec_file(s));
      write_if_changed(out_file, generate_pack(pack, version, all));
    } else {
      for (const auto& s : specs) {
        const SpecFile spec = read_spec_file(s);
        std::cout << s.string() << ": " << spec.spec.name << " ("
                  << morphomap::to_string(spec.spec.family) << ") ok\n";
      }
    }
  } catch (const std::exception& e) {
    // one write: the build may run several codegen steps at once on the same stderr
    std::cerr << std::string("morphomap-codegen: ") + e.what() + "\n";
    return 1;
  }
  return 0;
}
