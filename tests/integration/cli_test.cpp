// The morphomap command's messages as a user sees them (issue 23, "Messages, each seen wrong"):
// the built binary is run with arguments and its exit code, stdout and stderr are checked.
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"
#include "morphomap/codegen/generator.hpp"
#include "morphomap/codegen/spec_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::Not;

// A model that needs the test pack, which is only found through --plugins.
constexpr const char* kTestPackModel = R"({
  "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 1, "rate": 24},
  "components": { "tick": { "type": "testpack.Tick" } },
  "lines": { "modification": ["tick"] }
})";

TEST(Cli, PluginsIsTakenBeforeOrAfterTheSubcommand) {
  const auto dir = temp_dir("plugins");
  const std::string model = write_file(dir / "model.json", kTestPackModel).string();
  const std::string out = (dir / "out").string(), packs = MORPHOMAP_TEST_TEST_PACK_DIR;
  const auto without = run_morphomap({"run", model, "--quiet", "--out", out}, dir);
  EXPECT_EQ(without.exit_code, 2) << "the test pack should only be found through --plugins";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--plugins", packs, "run", model, "--quiet", "--out", out},
           {"run", model, "--plugins", packs, "--quiet", "--out", out},
           {"run", "--plugins", packs, model, "--quiet", "--out", out},
           {"run", model, "--quiet", "--plugins", "/no/such/dir", "--plugins", packs, "--out", out},
           {"validate", model, "--plugins", packs},
           {"describe", "testpack.Tick", "--plugins", packs}}) {
    const auto r = run_morphomap(args, dir);
    EXPECT_EQ(r.exit_code, 0) << ::testing::PrintToString(args) << "\n" << r.err;
    EXPECT_THAT(r.err, Not(HasSubstr("not expected"))) << ::testing::PrintToString(args);
  }
}

TEST(Cli, AModelCheckSaysWhyAPackWasRefusedEvenWhenQuiet) {
  const auto dir = temp_dir("refused");
  const std::string model =
      write_file(dir / "model.json",
                 R"({"morphomap": 1, "packs": ["wrongabi"], "components": {}, "lines": {}})")
          .string();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", model, "--quiet", "--plugins", MORPHOMAP_TEST_BAD_PACK_DIR},
           {"validate", model, "--plugins", MORPHOMAP_TEST_BAD_PACK_DIR}}) {
    const auto r = run_morphomap(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("/packs/0: pack 'wrongabi' was found on the plugin path but not "
                                 "loaded: pack 'wrongabi' ("));
    EXPECT_THAT(r.err, HasSubstr("rebuild the pack against this SDK"));
    EXPECT_THAT(r.err, Not(HasSubstr("is not on the plugin path")));
  }
}

// describe --json prints the spec in its own JSON form: read back as a spec file, every core
// component's gives the same generated code as its spec on disk.
TEST(Cli, DescribeJsonIsTheSpecsOwnJsonForm) {
  const auto dir = temp_dir("describe");
  int described = 0;
  for (const auto& entry : fs::directory_iterator(MORPHOMAP_TEST_CORE_SPEC_DIR)) {
    if (entry.path().extension() != ".xml" && entry.path().extension() != ".json") continue;
    const std::string name = entry.path().stem().string();
    const auto r = run_morphomap({"describe", "core." + name, "--json"}, dir);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto file = write_file(dir / (name + ".json"), r.out);
    morphomap::codegen::SpecFile described_spec, on_disk;
    ASSERT_NO_THROW(described_spec = morphomap::codegen::read_spec_file(file)) << r.out;
    on_disk = morphomap::codegen::read_spec_file(entry.path());
    described_spec.file = on_disk.file = name + ".spec";  // the header comment names the file
    EXPECT_EQ(morphomap::codegen::generate_component(described_spec, "core").header,
              morphomap::codegen::generate_component(on_disk, "core").header)
        << name;
    ++described;
  }
  EXPECT_GT(described, 30);
  const auto grid =
      nlohmann::json::parse(run_morphomap({"describe", "core.QuadGrid", "--json"}, dir).out);
  EXPECT_EQ(grid["component"], "QuadGrid");
  EXPECT_EQ(grid["state"]["reads"], nlohmann::json::array());
  EXPECT_EQ(grid["state"]["writes"], nlohmann::json::array({"gmap"}));
  EXPECT_TRUE(grid["params"][0]["min"].is_number_integer()) << grid["params"][0].dump();
  EXPECT_EQ(grid["params"][0]["max"].dump(), "100000");
  EXPECT_FALSE(grid["params"][2].contains("max"));  // unset, as in a spec file
}

// A model whose input file is elsewhere (as the dragon models' fetched mesh) validates with
// --input, and --set is checked as run checks it.
TEST(Cli, ValidateTakesInputAndSetAsRunDoes) {
  const auto dir = temp_dir("validate");
  const fs::path examples = MORPHOMAP_TEST_EXAMPLES_DIR;
  const auto model = dir / "cache.model.json";  // its motion, cloth_cache.pc2, is not beside it
  fs::copy_file(examples / "fine_tear" / "cache.model.json", model);
  const std::string motion = "motion=" + (examples / "fine_tear" / "cloth_cache.pc2").string();
  const auto missing = run_morphomap({"validate", model.string()}, dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/inputs/motion: no such file"));
  const auto given = run_morphomap({"validate", model.string(), "--input", motion}, dir);
  EXPECT_EQ(given.exit_code, 0) << given.err;
  EXPECT_THAT(given.out, HasSubstr("valid"));
  EXPECT_THAT(given.out, HasSubstr("frames 0..15"));  // the replaced motion's 16 frames
  const auto set =
      run_morphomap({"validate", model.string(), "--input", motion, "--set", "grid.width=-3"}, dir);
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_THAT(set.err, HasSubstr("--set grid.width: parameter 'width' = -3 is outside its range"));
  const auto malformed = run_morphomap({"validate", model.string(), "--set", "grid.width"}, dir);
  EXPECT_EQ(malformed.exit_code, 1);
  EXPECT_THAT(malformed.err, HasSubstr("--set grid.width: expected instance.param=VALUE"));
  EXPECT_EQ(run_morphomap({"graph", model.string(), "--input", motion}, dir).exit_code, 0);
}

/// The files `dir` holds, by name.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// --frames past the motion is refused before frame 0 (usage, exit 1), naming the motion's frame
// count, whether the motion is a file or made by an initial line; the model's own frames past a
// made motion are a model error at /frames/last.
TEST(Cli, FramesPastTheMotionAreRefusedBeforeFrameZero) {
  const auto dir = temp_dir("frames");
  const fs::path examples = MORPHOMAP_TEST_EXAMPLES_DIR;
  const auto out = dir / "out";
  const auto cache = run_morphomap({"run", (examples / "fine_tear" / "cache.model.json").string(),
                                    "--frames", "0:200", "--quiet", "--out", out.string()},
                                   dir);
  EXPECT_EQ(cache.exit_code, 1) << cache.err;
  EXPECT_THAT(cache.err, HasSubstr("frames 0:200 go past the motion's last frame: the motion has "
                                   "16 frames, 0 to 15; run at most to frame 15 (--frames 0:15)"));
  EXPECT_THAT(files_in(out), ::testing::Each(::testing::Eq("run.json")));  // no frame written
  const std::string fabric = (examples / "fabric_tearing" / "model.json").string();
  const auto made = run_morphomap({"run", fabric, "--set", "simulate.frames=10", "--frames", "2:20",
                                   "--quiet", "--out", (dir / "made").string()},
                                  dir);
  EXPECT_EQ(made.exit_code, 1) << made.err;
  EXPECT_THAT(made.err, HasSubstr("frames 2:20 go past the motion's last frame: the motion has 10 "
                                  "frames, 0 to 9; run at most to frame 9 (--frames 2:9)"));
  const auto model = run_morphomap(
      {"run", fabric, "--set", "simulate.frames=10", "--quiet", "--out", (dir / "m").string()},
      dir);
  EXPECT_EQ(model.exit_code, 2) << model.err;
  EXPECT_THAT(model.err, HasSubstr("/frames/last: frame 47 is past the motion's last frame (the "
                                   "motion has 10 frames, 0 to 9): make \"last\" at most 9"));
}

}  // namespace
