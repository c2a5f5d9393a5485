#pragma once
// Checkpoints (docs/design/0007-checkpoint-and-resume.md): written from an engine's public
// snapshot and resumed through its restore entry point, never from its insides
// (docs/design/0030-engine-snapshot-and-process-lines.md). A checkpoint's header says how the run
// it belongs to was started, so that `morphomap run --resume DIR` loads the model and sets the
// options the same way.

#include <filesystem>

#include "morphomap/host/engine.hpp"

namespace morphomap::host {

struct CheckpointHeader {
  std::filesystem::path model_file;  // as the run was given it
  std::string model_hash;
  ParamOverrides param_overrides;
  InputOverrides input_overrides;
  long long first_frame = 0, last_frame = 0, frame_step = 1;
  bool check = false;
  std::uint64_t max_steps_per_line = 0;
  long long checkpoint_every = 0;
  long long next_frame = 0;  // the first frame the resumed run makes
};

/// CheckpointError naming the first instance a checkpoint could not hold: a component that does
/// not say how to save its members, or an outlet of a pack-defined port type. The engine calls it
/// before frame 0 when checkpoint_every is set.
void check_checkpointable(const EngineSnapshot& run);
/// Writes <output>/checkpoint.mmck atomically (temporary file, fsync, rename); only between
/// frames.
void write_checkpoint(const EngineSnapshot& run);
/// Continues from <output>/checkpoint.mmck, before any step: Engine::restore, with the map, the
/// clusters, every outlet and every component's state, the records and the frame read from the
/// checkpoint. Files of the output directory that the checkpoint does not list (written after
/// it) are removed. Throws CheckpointError when the checkpoint does not belong to this model and
/// these options.
void resume_from_checkpoint(Engine& engine);

/// The header of <run_dir>/checkpoint.mmck; CheckpointError when missing or not a checkpoint.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& run_dir);
/// The options of the checkpointed run, writing into run_dir.
RunOptions resume_options(const CheckpointHeader& header, const std::filesystem::path& run_dir);

}  // namespace morphomap::host
