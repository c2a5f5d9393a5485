// Checkpoints and resume (issue 5): a run really killed with SIGKILL and resumed gives the same
// bytes as an uninterrupted one; a failing run leaves whole frames and names the failure; the
// engine steps one frame, one line or one component at a time.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "morphomap/host/checkpoint.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_resume_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

PackRegistry packs() {
  PackRegistry r;
  r.add_directory(MORPHOMAP_TEST_PACK_DIR);
  r.add_directory(MORPHOMAP_TEST_TEST_PACK_DIR);
  return r;
}

fs::path write_model(const fs::path& dir, const std::string& text) {
  const auto file = dir / "model.json";
  std::ofstream(file) << text;
  return file;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// run.json without what is measured: the time each line took.
std::string run_report_without_timings(const fs::path& file) {
  auto report = nlohmann::json::parse(read_bytes(file));
  for (auto& frame : report.at("frames")) frame.erase("ms");
  return report.dump(1);
}

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      const std::string name = fs::relative(e.path(), dir).generic_string();
      files[name] =
          name == "run.json" ? run_report_without_timings(e.path()) : read_bytes(e.path());
    }
  return files;
}

/// Every file of `a` in `b` with the same bytes (run.json: but its timings), and no other file.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto fa = files_of(a), fb = files_of(b);
  ASSERT_GT(fa.size(), 1u);
  for (const auto& [name, bytes] : fa) {
    const auto it = fb.find(name);
    ASSERT_NE(it, fb.end()) << name << " is missing from " << b;
    EXPECT_TRUE(it->second == bytes) << name << " differs between " << a << " and " << b;
  }
  for (const auto& [name, bytes] : fb)
    EXPECT_TRUE(fa.count(name)) << b << " has an extra file " << name;
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> morphomap_args(std::vector<std::string> run_args) {
  std::vector<std::string> args{MORPHOMAP_TEST_BINARY, "--plugins", MORPHOMAP_TEST_PACK_DIR,
                                "--plugins", MORPHOMAP_TEST_TEST_PACK_DIR};
  args.insert(args.end(), run_args.begin(), run_args.end());
  return args;
}

// A tearing, waving cloth long enough to be killed mid-way: Wave keeps the rest pose and TearRow
// how far it has torn (both saved by their save_state), and every frame is an OBJ file.
constexpr const char* kClothModel = R"({
  "morphomap": 1, "packs": ["core", "testpack"], "frames": {"first": 0, "last": 39, "rate": 24},
  "components": {
    "grid": { "type": "core.QuadGrid", "params": { "width": 24, "height": 12, "cell_size": 0.5 } },
    "tear": { "type": "core.TearRow", "params": { "row": 5, "grid_width": 24, "start_frame": 2, "edges_per_frame": 1 } },
    "wave": { "type": "core.Wave", "params": { "amplitude": 0.4, "wavelength": 6, "opening": 0.04, "split_y": 3.0 } },
    "save": { "type": "core.ObjSequence" },
    "slow": { "type": "testpack.Sleep", "params": { "ms": 30 } }
  },
  "lines": { "initial_geometry": ["grid"], "modification": ["tear"], "animation": ["wave"], "export": ["save", "slow"] }
})";

TEST(Resume, AKilledRunResumesToTheSameBytesAsAnUninterruptedOne) {
  const auto dir = temp_dir("kill");
  const auto model = write_model(dir, kClothModel).string();
  const auto whole = dir / "whole", killed = dir / "killed";
  ASSERT_EQ(
      wait_exit_code(spawn(morphomap_args({"run", model, "--out", whole.string(), "--quiet"}))), 0);

  const pid_t pid = spawn(morphomap_args(
      {"run", model, "--out", killed.string(), "--quiet", "--checkpoint-every", "5"}));
  const auto checkpoint = killed / kCheckpointFile;
  for (int i = 0; i < 6000 && !fs::exists(checkpoint); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(checkpoint)) << "no checkpoint after 30 s";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a few frames past the checkpoint
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: make the model slower";
  EXPECT_FALSE(fs::exists(killed / "run.json"));  // only a finished (or failed) run writes it
  const auto header = read_checkpoint_header(killed);
  EXPECT_GT(header.next_frame, 0);
  EXPECT_LE(header.next_frame, 39);
  EXPECT_EQ(header.checkpoint_every, 5);

  ASSERT_EQ(wait_exit_code(spawn(morphomap_args({"run", "--resume", killed.string(), "--quiet"}))),
            0);
  EXPECT_FALSE(fs::exists(checkpoint));  // a finished run leaves no checkpoint
  expect_same_outputs(whole, killed);
}

TEST(Resume, ResumeRefusesOptionsAndSaysWhatIsWrongWithAMissingCheckpoint) {
  const auto dir = temp_dir("refuse");
  const auto model = write_model(dir, kClothModel).string();
  fs::create_directories(dir / "empty");
  EXPECT_EQ(wait_exit_code(
                spawn(morphomap_args({"run", "--resume", (dir / "empty").string(), "--quiet"}))),
            5);
  EXPECT_EQ(
      wait_exit_code(spawn(morphomap_args({"run", "--resume", dir.string(), "--frames", "0:3"}))),
      1);
  EXPECT_THROW(read_checkpoint_header(dir / "empty"), CheckpointError);
}

// The tearing fabric (clusters, a sensor, an updater, a simulation made in an initial line),
// stopped after 13 frames with a checkpoint at 10, then resumed in a new engine.
TEST(Resume, ClustersOutletsAndComponentStateComeBackInANewEngine) {
  const auto registry = packs();
  const Model model = load_model(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / "model.json", registry);
  const auto dir = temp_dir("fabric");
  RunOptions whole_options(dir / "whole");
  whole_options.last = 23;
  Engine whole(model, whole_options);
  whole.run();

  RunOptions options(dir / "resumed");
  options.last = 23;
  options.checkpoint_every = 10;
  {
    Engine first(model, options);
    for (int i = 0; i < 13; ++i) ASSERT_TRUE(first.step());
    ASSERT_TRUE(fs::exists(options.output_dir / kCheckpointFile));
  }  // dropped without finishing, as a killed run is
  Engine resumed(model, options);
  resumed.resume();
  EXPECT_EQ(resumed.records().size(), 10u);
  EXPECT_EQ(resumed.position().frame, 10);
  resumed.run();
  expect_same_outputs(whole.state().output_dir, options.output_dir);
  EXPECT_EQ(resumed.state().clusters.size(), whole.state().clusters.size());
  EXPECT_TRUE(std::equal(
      resumed.state().clusters.neighbours().begin(), resumed.state().clusters.neighbours().end(),
      whole.state().clusters.neighbours().begin(), whole.state().clusters.neighbours().end()));
  ASSERT_EQ(resumed.records().size(), whole.records().size());
  for (std::size_t i = 0; i < whole.records().size(); ++i) {
    EXPECT_EQ(resumed.records()[i].darts, whole.records()[i].darts) << "frame " << i;
    EXPECT_EQ(resumed.records()[i].cells, whole.records()[i].cells) << "frame " << i;
  }
}

// imaginary_box (a 3-map cut by new sheets at frame 12, then parted by core.PartPieces from the
// frame it first saw two pieces): resumed from frame 15, the parting carries on from 12, not 15.
TEST(Resume, TheImaginaryBoxPartsFromItsOwnFrameAfterAResume) {
  const auto registry = packs();
  const Model model = load_model(
      fs::path(MORPHOMAP_TEST_FABRIC_DIR).parent_path() / "imaginary_box" / "model.json", registry);
  const auto dir = temp_dir("box");
  Engine whole(model, RunOptions(dir / "whole"));
  whole.run();
  RunOptions options(dir / "resumed");
  options.checkpoint_every = 15;
  {
    Engine first(model, options);
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(first.step());
  }
  Engine resumed(model, options);
  resumed.resume();
  EXPECT_EQ(resumed.position().frame, 15);
  resumed.run();
  expect_same_outputs(whole.state().output_dir, options.output_dir);
}

constexpr const char* kCounterModel = R"({
  "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 9},
  "components": {
    "count": { "type": "testpack.Counter", "params": { "scale": 3 } },
    "acc": { "type": "testpack.Accumulate" },
    "collect": { "type": "testpack.Collect", "inputs": { "value": "count.value" } }
  },
  "lines": { "frame_updaters": ["count", "acc"], "export": ["collect"] }
})";

TEST(Resume, ComponentMembersAndOutletValuesAreRestored) {
  const auto dir = temp_dir("members");
  const auto registry = packs();
  const Model model = load_model(write_model(dir, kCounterModel), registry);
  RunOptions options(dir / "out");
  options.checkpoint_every = 4;
  {
    Engine first(model, options);
    for (int i = 0; i < 6; ++i) first.step();
  }
  Engine resumed(model, options);
  resumed.resume();
  // after frames 0..3: Accumulate's members (its save_state) and Collect's outlet (the
  // checkpoint's)
  EXPECT_EQ(std::any_cast<std::int64_t>(resumed.outlet("acc", "sum").value), 0 + 1 + 2 + 3);
  EXPECT_EQ(std::any_cast<Ints>(resumed.outlet("collect", "all").value), (Ints{0, 3, 6, 9}));
  resumed.run();
  EXPECT_EQ(std::any_cast<std::int64_t>(resumed.outlet("acc", "sum").value), 45);
  EXPECT_EQ(std::any_cast<Ints>(resumed.outlet("acc", "history").value),
            (Ints{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(std::any_cast<Ints>(resumed.outlet("collect", "all").value).size(), 10u);
}

TEST(Resume, ResumeRefusesAnotherModel) {
  const auto dir = temp_dir("other");
  const auto registry = packs();
  const Model model = load_model(write_model(dir, kCounterModel), registry);
  RunOptions options(dir / "out");
  options.checkpoint_every = 2;
  {
    Engine first(model, options);
    for (int i = 0; i < 3; ++i) first.step();
  }
  const Model other = load_model(write_model(dir, kCounterModel), registry, {{"count.scale", "4"}});
  Engine wrong(other, options);
  try {
    wrong.resume();
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another model or other --set values"));
  }
}

TEST(Resume, ACheckpointRefusesBeforeFrameZeroWhatItCannotHold) {
  const auto dir = temp_dir("refused");
  const auto registry = packs();
  const Model hoarding = load_model(write_model(dir, R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 3},
    "components": { "keep": { "type": "testpack.Hoarder" } }, "lines": { "frame_updaters": ["keep"] }
  })"),
                                    registry);
  RunOptions options(dir / "out");
  options.checkpoint_every = 1;
  try {
    Engine engine(hoarding, options);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("component 'keep' (testpack.Hoarder)"));
    EXPECT_THAT(
        e.what(),
        HasSubstr("needs save_state and load_state overrides, or `static constexpr Persistence "
                  "persistence_kind = Persistence::stateless;`"));
  }
  options.checkpoint_every = 0;
  EXPECT_NO_THROW(Engine(hoarding, options).run());  // without checkpoints it runs

  const Model blob = load_model(write_model(dir, R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 3},
    "components": { "make": { "type": "testpack.BlobMaker" } }, "lines": { "frame_updaters": ["make"] }
  })"),
                                registry);
  options.checkpoint_every = 1;
  try {
    Engine engine(blob, options);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("outlet 'make.blob'"));
    EXPECT_THAT(e.what(), HasSubstr("'testpack.blob'"));
  }
}

TEST(Failure, EveryFrameBeforeTheFailureIsWholeAndTheReportNamesIt) {
  const auto dir = temp_dir("fail");
  const auto registry = packs();
  const std::string model_text = R"({
    "morphomap": 1, "packs": ["core", "testpack"], "frames": {"first": 0, "last": 6},
    "components": {
      "grid": { "type": "core.QuadGrid", "params": { "width": 6, "height": 4 } },
      "wave": { "type": "core.Wave", "params": { "split_y": 2.0 } },
      "save": { "type": "core.ObjSequence" },
      "boom": { "type": "testpack.Thrower", "params": { "at": AT } }
    },
    "lines": { "initial_geometry": ["grid"], "animation": ["wave"], "export": ["save", "boom"] }
  })";
  auto with_at = [&](int at) {
    std::string t = model_text;
    t.replace(t.find("AT"), 2, std::to_string(at));
    return t;
  };
  // the oracle: the same frames from a run whose Thrower never fires
  fs::create_directories(dir / "ok");
  const Model fine = load_model(write_model(dir / "ok", with_at(99)), registry);
  Engine(fine, RunOptions(dir / "ok" / "out")).run();

  const Model failing = load_model(write_model(dir, with_at(4)), registry);
  Engine engine(failing, RunOptions(dir / "out"));
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(e.frame(), 4);
    EXPECT_EQ(e.instance(), "boom");
    EXPECT_THAT(e.what(), HasSubstr("frame 4, line export, component 'boom' (testpack.Thrower)"));
  }
  const auto report = nlohmann::json::parse(read_bytes(dir / "out" / "run.json"));
  EXPECT_EQ(report["status"], "failed");
  EXPECT_EQ(report["failure"]["frame"], 4);
  EXPECT_EQ(report["failure"]["component"], "boom");
  EXPECT_EQ(report["frames"].size(), 4u);
  // frames 0..3 are whole and equal to the oracle's; frame 4's file was written before the
  // Thrower ran in the same line, whole too; nothing half-written is left
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    const auto name = e.path().filename().string();
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
    if (name == "run.json") continue;
    EXPECT_EQ(read_bytes(e.path()), read_bytes(dir / "ok" / "out" / name)) << name;
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_0003.obj"));
  EXPECT_FALSE(fs::exists(dir / "out" / "frame_0005.obj"));
}

}  // namespace
}  // namespace morphomap::host
