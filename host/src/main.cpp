// The morphomap command line.
//
// Exit codes: 0 success, 1 usage error, 2 bad model file, 3 bad input data, 4 a component failed,
// 5 a checkpoint cannot be written or resumed from.
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/model_graph.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/version.hpp"
#include "motion_cli.hpp"
#include "progress.hpp"
#include "render/render_command.hpp"
#include "render/run_render_flags.hpp"
#include "scaffold.hpp"
#include "spec_json.hpp"
#include "studio/studio_command.hpp"
#include "subcommand.hpp"

namespace {

namespace fs = std::filesystem;
using namespace morphomap;
using namespace morphomap::host;

enum ExitCode {
  kOk = 0,
  kUsage = 1,
  kBadModel = 2,
  kBadInput = 3,
  kComponentFailed = 4,
  kCheckpoint = 5
};

PackRegistry load_packs(const std::vector<fs::path>& plugin_dirs, bool quiet) {
  PackRegistry registry;
  for (const auto& dir : PackRegistry::search_path(plugin_dirs))
    if (fs::is_directory(dir)) registry.add_directory(dir);
  if (!quiet)
    for (const auto& d : registry.diagnostics()) std::cerr << "morphomap: " << d << "\n";
  return registry;
}

bool parse_frames(const std::string& text, RunOptions& options) {
  long long a = 0, b = 0, step = 1;
  char tail = 0;
  const int n = std::sscanf(text.c_str(), "%lld:%lld:%lld%c", &a, &b, &step, &tail);
  if (n != 2 && n != 3) return false;
  if (step < 1 || b < a) return false;
  options.first = a;
  options.last = b;
  options.frame_step = step;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "morphomap: animate topological transformations (motion, G-maps and their free association)"};
  app.set_version_flag("--version", std::string("morphomap ") + kVersionString);
  app.require_subcommand(1);
  std::vector<fs::path> plugin_dirs;
  app.add_option("--plugins", plugin_dirs,
                 "a directory of component packs (repeatable; searched first)");

  auto* run = app.add_subcommand("run", "run a model frame by frame");
  fs::path model_file;
  fs::path out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  run->add_option("model", model_file, "the model file (JSON); with --resume, only if it moved")
      ->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "output directory (default: morphomap-out/<model name>)");
  run->add_option("--set", sets, "override a parameter: instance.param=VALUE (repeatable)");
  std::vector<std::string> input_args;
  run->add_option("--input", input_args,
                  "replace an input file: NAME=FILE, e.g. motion=cloth.pc2 (repeatable)");
  run->add_flag("--quiet,-q", quiet, "print nothing but errors");
  std::string frames;
  bool check = false;
  run->add_option("--frames", frames,
                  "frame range A:B or A:B:S (every S-th frame), overriding the model's");
  run->add_flag(
      "--check", check,
      "validate the G-map after every topological modifier; stop at the first broken rule");
  std::uint64_t max_steps = RunOptions{}.max_steps_per_line;
  run->add_option("--max-steps", max_steps,
                  "stop a line that runs more steps than this in one frame")
      ->capture_default_str();
  long long checkpoint_every = 0;
  fs::path resume_dir;
  run->add_option("--checkpoint-every", checkpoint_every,
                  "write DIR/checkpoint.mmck every K frames (atomically)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--resume", resume_dir,
                  "continue the killed run in DIR from its checkpoint, with its options")
      ->check(CLI::ExistingDirectory);
  render::RunRenderFlags render_flags;
  render_flags.add_to(*run);

  auto* graph =
      app.add_subcommand("graph", "print the model's lines and connections as Graphviz dot");
  graph->add_option("model", model_file, "the model file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);

  auto* validate = app.add_subcommand("validate", "check a model without running it");
  validate->add_option("model", model_file, "the model file (JSON)")
      ->required()
      ->check(CLI::ExistingFile);

  auto* components = app.add_subcommand("components", "list the components of every loaded pack");
  bool as_json = false;
  components->add_flag("--json", as_json, "machine-readable output (stable)");

  auto* describe = app.add_subcommand("describe", "print the spec of one component");
  std::string component_type;
  describe->add_option("component", component_type, "pack.Component")->required();
  describe->add_flag("--json", as_json, "machine-readable output (stable)");

  auto* scaffold =
      app.add_subcommand("new-component", "write a spec and a snippet that build and load at once");
  ScaffoldRequest request;
  scaffold->add_option("--pack", request.pack, "the pack (lower case)")->required();
  scaffold->add_option("--family", request.family, "sensor, global_clusterer, ..., io")->required();
  scaffold->add_option("--name", request.name, "the component (UpperCamelCase)")->required();
  scaffold->add_option("--format", request.format, "xml or json")->capture_default_str();
  scaffold->add_option("--root", request.root, "the project root (default: here)");

  // Subcommands defined in their own files (one line each here).
  std::vector<Subcommand> subcommands;
  subcommands.push_back(add_render_command(app));
  subcommands.push_back(add_motion_command(app));
  subcommands.push_back(add_simulate_command(app));
  subcommands.push_back(add_studio_command(app, plugin_dirs));

  CLI11_PARSE(app, argc, argv);
  for (const auto& s : subcommands)
    if (*s.app) return s.run();

  if (*scaffold) {
    try {
      for (const auto& f : scaffold_component(request)) std::cout << "wrote " << f.string() << "\n";
      std::cout << "build the pack, then: morphomap describe " << request.pack << "."
                << request.name << "\n";
      return kOk;
    } catch (const std::exception& e) {
      std::cerr << "morphomap new-component: " << e.what() << "\n";
      return kUsage;
    }
  }

  ParamOverrides overrides;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      std::cerr << "morphomap: --set " << s << ": expected instance.param=VALUE\n";
      return kUsage;
    }
    overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }

  InputOverrides inputs;
  for (const auto& s : input_args) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "morphomap: --input " << s << ": expected NAME=FILE\n";
      return kUsage;
    }
    inputs[s.substr(0, eq)] = s.substr(eq + 1);
  }

  const PackRegistry packs = load_packs(plugin_dirs, quiet);
  try {
    if (*components) {
      if (as_json) {
        std::cout << all_specs_json(packs).dump(2) << "\n";
        return kOk;
      }
      for (const auto& [name, pack] : packs.packs())
        for (const auto& entry : pack->body->components)
          std::cout << name << "." << entry.spec.name << "  (" << to_string(entry.spec.family)
                    << ")  " << entry.spec.doc << "\n";
      return kOk;
    }
    if (*describe) {
      std::string why;
      const auto resolved = packs.resolve(component_type, &why);
      if (!resolved.entry) {
        std::cerr << "morphomap describe: " << why << "\n";
        return kUsage;
      }
      const auto j = spec_json(resolved.pack->name(), resolved.entry->spec);
      if (as_json) {
        std::cout << j.dump(2) << "\n";
        return kOk;
      }
      std::cout << j["name"].get<std::string>() << "  (" << j["family"].get<std::string>()
                << ", pack " << resolved.pack->name() << " " << resolved.pack->version() << ")\n  "
                << j["doc"].get<std::string>() << "\n";
      for (const auto& p : resolved.entry->spec.params)
        std::cout << "  param  " << p.name << ": " << to_string(p.type) << " = "
                  << to_string(p.default_value) << (p.min ? "  min " + format_number(*p.min) : "")
                  << (p.max ? "  max " + format_number(*p.max) : "") << "  " << p.doc << "\n";
      for (const auto& p : resolved.entry->spec.inlets)
        std::cout << "  inlet  " << p.name << ": " << p.type << (p.optional ? " (optional)" : "")
                  << "  " << p.doc << "\n";
      for (const auto& p : resolved.entry->spec.outlets)
        std::cout << "  outlet " << p.name << ": " << p.type << "  " << p.doc << "\n";
      std::cout << "  reads: " << state_names(resolved.entry->spec.reads)
                << "; writes: " << state_names(resolved.entry->spec.writes) << "\n";
      return kOk;
    }
    std::optional<CheckpointHeader> resumed;
    if (*run && !resume_dir.empty()) {
      if (!sets.empty() || !input_args.empty() || !frames.empty() || !out_dir.empty() || check ||
          checkpoint_every) {
        std::cerr << "morphomap run: --resume continues a run with the options it was started "
                     "with: give no --set, "
                     "--input, --frames, --out, --check or --checkpoint-every\n";
        return kUsage;
      }
      resumed = read_checkpoint_header(resume_dir);
      if (model_file.empty()) model_file = resumed->model_file;
      if (!fs::exists(model_file))
        throw CheckpointError(
            "the checkpointed run's model " + model_file.string() +
            " is not found from here: give it again, morphomap run MODEL --resume DIR");
      overrides = resumed->param_overrides;
      inputs = resumed->input_overrides;
    } else if (*run && model_file.empty()) {
      std::cerr << "morphomap run: give a model file (or --resume DIR)\n";
      return kUsage;
    }
    const Model model = load_model(model_file, packs, overrides, inputs);
    if (*validate) {
      std::cout << model_file.string() << ": valid (" << model.instances.size()
                << " component instances, frames " << model.first_frame << ".." << model.last_frame
                << ")\n";
      return kOk;
    }
    if (*graph) {
      write_dot(model, build_model_graph(model), std::cout);
      return kOk;
    }
    if (out_dir.empty()) out_dir = fs::path("morphomap-out") / model_file.parent_path().filename();
    RunOptions options;
    options.output_dir = out_dir;
    options.check = check;
    options.max_steps_per_line = max_steps;
    options.checkpoint_every = checkpoint_every;
    options.param_overrides = overrides;
    options.input_overrides = inputs;
    if (resumed) options = resume_options(*resumed, out_dir = resume_dir);
    options.compute_unread_outlets = false;  // nothing outside the model reads an outlet here
    if (!frames.empty() && !parse_frames(frames, options)) {
      std::cerr << "morphomap run: --frames " << frames
                << ": expected A:B or A:B:S with integers, S >= 1\n";
      return kUsage;
    }
    std::unique_ptr<render::RunRenderer> renderer;
    try {
      renderer = render_flags.make(out_dir, options.first.value_or(model.first_frame),
                                   options.last.value_or(model.last_frame), options.frame_step,
                                   quiet ? nullptr : &std::cout);
    } catch (const std::invalid_argument& e) {
      std::cerr << "morphomap run: " << e.what() << "\n";
      return kUsage;
    }
    Engine engine(model, options);
    if (resumed) engine.resume();
    Progress progress(quiet ? nullptr : &std::cout, engine.frame_count());
    try {
      engine.run([&](const FrameRecord& r) {
        if (renderer) renderer->frame(engine.state());
        progress.frame(r);
      });
    } catch (...) {
      try {
        if (renderer) renderer->finish();  // what was rendered before the failure stays whole
      } catch (const std::exception& e) {
        std::cerr << "morphomap: " << e.what() << "\n";
      }
      throw;
    }
    if (renderer) renderer->finish();
    progress.done();
    if (!quiet)
      std::cout << "morphomap: output written to " << fs::absolute(out_dir).string() << "\n";
    return kOk;
  } catch (const ModelError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadModel;
  } catch (const RunError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kComponentFailed;
  } catch (const CheckpointError& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kCheckpoint;
  } catch (const std::exception& e) {
    std::cerr << "morphomap: " << e.what() << "\n";
    return kBadInput;
  }
}
