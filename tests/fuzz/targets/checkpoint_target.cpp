// Checkpoint load: the header reader, then Engine::resume of tests/fuzz/small_model.json from the
// input as its checkpoint.mmck. A resumed engine has a valid map and runs its remaining frames,
// every map checked after each modifier; a checkpoint it cannot take is a CheckpointError. Saved
// component state it takes but a component then cannot work with must stop the run with a
// RunError naming the frame and the instance, like any failing frame.
#include "fuzz_target.hpp"
#include "host_fixture.hpp"
#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::fuzz {
namespace {

const host::Model& small_model() {
  static const host::Model model = host::load_model(small_model_file(), core_packs());
  return model;
}

void resume_and_finish(const std::filesystem::path& run_dir) {
  host::RunOptions options(run_dir);
  options.check = true;
  options.max_steps_per_line = 1000;
  host::Engine engine(small_model(), options);
  engine.resume();
  if (engine.state().gmap) {
    const auto validity = engine.state().gmap->validate();
    require(validity.ok, "the resumed map is not valid: " + validity.message);
  }
  (void)refused_on<host::RunError>([&] {
    while (engine.step()) {
    }
  });
}

MORPHOMAP_FUZZ_TARGET(checkpoint, [](Bytes bytes) {
  const auto run_dir = scratch_dir() / "run";
  std::filesystem::create_directories(run_dir);
  write_scratch("run/checkpoint.mmck", bytes);
  const Verdict header =
      refused_on<host::CheckpointError>([&] { (void)host::read_checkpoint_header(run_dir); });
  const Verdict resumed = refused_on<host::CheckpointError>([&] { resume_and_finish(run_dir); });
  require(header == Verdict::accepted || resumed == Verdict::refused,
          "a checkpoint whose header is refused resumes");
  return resumed;
});

}  // namespace
}  // namespace morphomap::fuzz
