#pragma once
// Reading a checkpoint's header: how the run it belongs to was started, so that
// `morphomap run --resume DIR` loads the model and sets the options the same way. Writing and
// resuming are Engine::write_checkpoint and Engine::resume.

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

/// The header of <run_dir>/checkpoint.mmck; CheckpointError when missing or not a checkpoint.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& run_dir);
/// The options of the checkpointed run, writing into run_dir.
RunOptions resume_options(const CheckpointHeader& header, const std::filesystem::path& run_dir);

}  // namespace morphomap::host
