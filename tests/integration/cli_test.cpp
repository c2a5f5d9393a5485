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

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

fs::path temp_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("morphomap_cli_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `program` with `args`, its stdout and stderr into files of `scratch`, and waits for it.
CliResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
    ::dup2(::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

/// `morphomap ARGS...` with the default plugin path only (the core and physics packs beside it).
CliResult morphomap(const std::vector<std::string>& args, const fs::path& scratch) {
  return run_program(MORPHOMAP_TEST_BINARY, args, scratch);
}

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
  const auto without = morphomap({"run", model, "--quiet", "--out", out}, dir);
  EXPECT_EQ(without.exit_code, 2) << "the test pack should only be found through --plugins";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--plugins", packs, "run", model, "--quiet", "--out", out},
           {"run", model, "--plugins", packs, "--quiet", "--out", out},
           {"run", "--plugins", packs, model, "--quiet", "--out", out},
           {"run", model, "--quiet", "--plugins", "/no/such/dir", "--plugins", packs, "--out", out},
           {"validate", model, "--plugins", packs},
           {"describe", "testpack.Tick", "--plugins", packs}}) {
    const auto r = morphomap(args, dir);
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
    const auto r = morphomap(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("/packs/0: pack 'wrongabi' was found on the plugin path but not "
                                 "loaded: pack 'wrongabi' ("));
    EXPECT_THAT(r.err, HasSubstr("rebuild the pack against this SDK"));
    EXPECT_THAT(r.err, Not(HasSubstr("is not on the plugin path")));
  }
}

}  // namespace
