#include "model_commands.hpp"

#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "component_reference.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/model_graph.hpp"
#include "spec_json.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

struct ModelArgs {
  fs::path model_file;
  OverrideArgs overrides;  // --set and --input, as run takes them
};

/// The model with the arguments' --set and --input applied; nothing when one of those is
/// malformed (said why on stderr).
std::optional<Model> load_with_overrides(const ModelArgs& args, const std::vector<fs::path>& dirs) {
  ParamOverrides overrides;
  InputOverrides inputs;
  if (!parse_overrides(args.overrides, overrides, inputs)) return std::nullopt;
  return load_model(args.model_file, load_packs(dirs, false), overrides, inputs);
}

struct ComponentArgs {
  std::string type;
  bool as_json = false;
  bool as_markdown = false;
};

int validate(const ModelArgs& args, const std::vector<fs::path>& plugin_dirs) {
  return with_exit_codes([&] {
    const std::optional<Model> model = load_with_overrides(args, plugin_dirs);
    if (!model) return int{kUsage};
    std::cout << args.model_file.string() << ": valid (" << model->instances.size()
              << " component instances, frames " << model->first_frame << ".." << model->last_frame
              << ")\n";
    return int{kOk};
  });
}

int graph(const ModelArgs& args, const std::vector<fs::path>& plugin_dirs) {
  return with_exit_codes([&] {
    const std::optional<Model> model = load_with_overrides(args, plugin_dirs);
    if (!model) return int{kUsage};
    write_dot(*model, build_model_graph(*model), std::cout);
    return int{kOk};
  });
}

int components(const ComponentArgs& args, const std::vector<fs::path>& plugin_dirs) {
  const PackRegistry packs = load_packs(plugin_dirs, false);
  if (args.as_json) {
    std::cout << all_specs_json(packs).dump(2) << "\n";
    return kOk;
  }
  if (args.as_markdown) {
    write_component_reference(packs, std::cout);
    return kOk;
  }
  for (const auto& [name, pack] : packs.packs())
    for (const auto& entry : pack->body->components)
      std::cout << name << "." << entry.spec.name << "  (" << to_string(entry.spec.family) << ")  "
                << entry.spec.doc << "\n";
  return kOk;
}

/// "  one of: a, b" for an enum parameter, else "".
std::string choices_text(const ParamSpec& p) {
  std::string names;
  for (const auto& c : p.choices) names += (names.empty() ? "" : ", ") + c;
  return names.empty() ? "" : "  one of: " + names;
}

void print_spec(const ResolvedComponent& resolved) {
  const ComponentSpec& spec = resolved.entry->spec;
  std::cout << resolved.pack->name() << "." << spec.name << "  (" << to_string(spec.family)
            << ", pack " << resolved.pack->name() << " " << resolved.pack->version() << ")\n  "
            << spec.doc << "\n";
  for (const auto& p : spec.params)
    std::cout << "  param  " << p.name << ": " << to_string(p.type) << " = "
              << to_string(p.default_value) << (p.min ? "  min " + format_number(*p.min) : "")
              << (p.max ? "  max " + format_number(*p.max) : "") << choices_text(p) << "  " << p.doc
              << "\n";
  for (const auto& p : spec.inlets)
    std::cout << "  inlet  " << p.name << ": " << p.type << (p.optional ? " (optional)" : "")
              << "  " << p.doc << "\n";
  for (const auto& p : spec.outlets)
    std::cout << "  outlet " << p.name << ": " << p.type << "  " << p.doc << "\n";
  std::cout << "  reads: " << state_names(spec.reads) << "; writes: " << state_names(spec.writes)
            << "\n";
}

int describe(const ComponentArgs& args, const std::vector<fs::path>& plugin_dirs) {
  const PackRegistry packs = load_packs(plugin_dirs, false);
  std::string why;
  const auto resolved = packs.resolve(args.type, &why);
  if (!resolved.entry) {
    std::cerr << "morphomap describe: " << why << "\n";
    return kUsage;
  }
  if (args.as_json)
    std::cout << spec_file_json(resolved.entry->spec).dump(2) << "\n";
  else
    print_spec(resolved);
  return kOk;
}

}  // namespace

std::vector<Subcommand> add_model_commands(CLI::App& app,
                                           const std::vector<fs::path>& plugin_dirs) {
  std::vector<Subcommand> out;
  for (const bool is_graph : {true, false}) {
    auto args = std::make_shared<ModelArgs>();
    auto* cmd = is_graph ? app.add_subcommand(
                               "graph", "print the model's lines and connections as Graphviz dot")
                         : app.add_subcommand("validate", "check a model without running it");
    cmd->add_option("model", args->model_file, "the model file (JSON)")
        ->required()
        ->check(CLI::ExistingFile);
    add_override_options(*cmd, args->overrides);
    out.push_back({cmd, [args, &plugin_dirs, is_graph] {
                     return is_graph ? graph(*args, plugin_dirs) : validate(*args, plugin_dirs);
                   }});
  }
  auto list_args = std::make_shared<ComponentArgs>();
  auto* list = app.add_subcommand("components", "list the components of every loaded pack");
  list->add_flag("--json", list_args->as_json, "machine-readable output (stable)");
  list->add_flag("--markdown", list_args->as_markdown,
                 "the component reference: docs, parameters, ports and state of each (Markdown)");
  out.push_back({list, [list_args, &plugin_dirs] { return components(*list_args, plugin_dirs); }});

  auto one_args = std::make_shared<ComponentArgs>();
  auto* one = app.add_subcommand("describe", "print the spec of one component");
  one->add_option("component", one_args->type, "pack.Component")->required();
  one->add_flag("--json", one_args->as_json, "machine-readable output (stable)");
  out.push_back({one, [one_args, &plugin_dirs] { return describe(*one_args, plugin_dirs); }});
  return out;
}

}  // namespace morphomap::host
