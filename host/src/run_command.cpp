#include "run_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "progress.hpp"
#include "render/run_render_flags.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  fs::path model_file, out_dir, resume_dir;
  OverrideArgs overrides;
  std::string frames;
  bool quiet = false, check = false, sync_writes = false;
  std::uint64_t max_steps = RunOptions{}.max_steps_per_line;
  long long checkpoint_every = 0;
  render::RunRenderFlags render_flags;
};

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

/// --resume DIR: the checkpointed run's model and overrides replace the arguments'.
std::optional<CheckpointHeader> read_resume(RunArgs& args, ParamOverrides& overrides,
                                            InputOverrides& inputs) {
  const CheckpointHeader resumed = read_checkpoint_header(args.resume_dir);
  if (args.model_file.empty()) args.model_file = resumed.model_file;
  if (!fs::exists(args.model_file))
    throw CheckpointError(
        "the checkpointed run's model " + args.model_file.string() +
        " is not found from here: give it again, morphomap run MODEL --resume DIR");
  overrides = resumed.param_overrides;
  inputs = resumed.input_overrides;
  return resumed;
}

RunOptions run_options(const RunArgs& args, const ParamOverrides& overrides,
                       const InputOverrides& inputs) {
  RunOptions options;
  options.output_dir = args.out_dir;
  options.check = args.check;
  options.max_steps_per_line = args.max_steps;
  options.checkpoint_every = args.checkpoint_every;
  options.param_overrides = overrides;
  options.input_overrides = inputs;
  return options;
}

/// Runs the engine, rendering and printing progress; what was rendered before a failure is
/// finished whole before the failure propagates.
void run_engine(const Model& model, const RunOptions& options, bool resumed, bool quiet,
                render::RunRenderer* renderer) {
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
      if (renderer) renderer->finish();
    } catch (const std::exception& e) {
      std::cerr << "morphomap: " << e.what() << "\n";
    }
    throw;
  }
  if (renderer) renderer->finish();
  progress.done();
}

int run(RunArgs& args, const std::vector<fs::path>& plugin_dirs) {
  ParamOverrides overrides;
  InputOverrides inputs;
  if (!parse_overrides(args.overrides, overrides, inputs)) return kUsage;
  const PackRegistry packs = load_packs(plugin_dirs, args.quiet);
  return with_exit_codes([&] {
    std::optional<CheckpointHeader> resumed;
    if (!args.resume_dir.empty()) {
      if (!args.overrides.empty() || !args.frames.empty() || !args.out_dir.empty() || args.check ||
          args.checkpoint_every) {
        std::cerr << "morphomap run: --resume continues a run with the options it was started "
                     "with: give no --set, --input, --frames, --out, --check or "
                     "--checkpoint-every\n";
        return int{kUsage};
      }
      resumed = read_resume(args, overrides, inputs);
    } else if (args.model_file.empty()) {
      std::cerr << "morphomap run: give a model file (or --resume DIR)\n";
      return int{kUsage};
    }
    const Model model = load_model(args.model_file, packs, overrides, inputs);
    if (args.out_dir.empty())
      args.out_dir = fs::path("morphomap-out") / args.model_file.parent_path().filename();
    RunOptions options = run_options(args, overrides, inputs);
    if (resumed) options = resume_options(*resumed, args.out_dir = args.resume_dir);
    options.compute_unread_outlets = false;  // nothing outside the model reads an outlet here
    options.background_writes = !args.sync_writes;  // the same bytes either way
    if (!args.frames.empty() && !parse_frames(args.frames, options)) {
      std::cerr << "morphomap run: --frames " << args.frames
                << ": expected A:B or A:B:S with integers, S >= 1\n";
      return int{kUsage};
    }
    std::unique_ptr<render::RunRenderer> renderer;
    try {
      renderer = args.render_flags.make(args.out_dir, options.first.value_or(model.first_frame),
                                        options.last.value_or(model.last_frame), options.frame_step,
                                        args.quiet ? nullptr : &std::cout);
    } catch (const std::invalid_argument& e) {
      std::cerr << "morphomap run: " << e.what() << "\n";
      return int{kUsage};
    }
    run_engine(model, options, resumed.has_value(), args.quiet, renderer.get());
    if (!args.quiet)
      std::cout << "morphomap: output written to " << fs::absolute(args.out_dir).string() << "\n";
    return int{kOk};
  });
}

}  // namespace

Subcommand add_run_command(CLI::App& app, const std::vector<fs::path>& plugin_dirs) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "run a model frame by frame");
  cmd->add_option("model", args->model_file,
                  "the model file (JSON); with --resume, only if it moved")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out_dir, "output directory (default: morphomap-out/<model name>)");
  add_override_options(*cmd, args->overrides);
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing but errors");
  cmd->add_option("--frames", args->frames,
                  "frame range A:B or A:B:S (every S-th frame), overriding the model's");
  cmd->add_flag(
      "--check", args->check,
      "validate the G-map after every topological modifier; stop at the first broken rule");
  cmd->add_flag("--sync-writes", args->sync_writes,
                "write every frame file before the frame ends (the same bytes; by default they "
                "are written while the next frames run, and the run waits for them at its end)");
  cmd->add_option("--max-steps", args->max_steps,
                  "stop a line that runs more steps than this in one frame")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "write DIR/checkpoint.mmck every K frames (atomically)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--resume", args->resume_dir,
                  "continue the killed run in DIR from its checkpoint, with its options")
      ->check(CLI::ExistingDirectory);
  args->render_flags.add_to(*cmd);
  return {cmd, [args, &plugin_dirs] { return run(*args, plugin_dirs); }};
}

}  // namespace morphomap::host
