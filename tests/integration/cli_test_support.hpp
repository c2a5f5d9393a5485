#pragma once
// Shared by the command-line tests: a scratch folder, files in and out, and the built morphomap
// run as a user runs it, its exit code, stdout and stderr kept.
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cli_test {

namespace fs = std::filesystem;

inline fs::path temp_dir(const std::string& name) {
  const auto dir =
      fs::temp_directory_path() / ("morphomap_cli_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline fs::path write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

inline std::string read_text(const fs::path& file) {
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
inline CliResult run_program(const std::string& program, const std::vector<std::string>& args,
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
inline CliResult run_morphomap(const std::vector<std::string>& args, const fs::path& scratch) {
  return run_program(MORPHOMAP_TEST_BINARY, args, scratch);
}

}  // namespace cli_test
