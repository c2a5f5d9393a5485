#pragma once
// What the library's tests share: a scratch folder, files in and out, and the built morphomap run
// as a user runs it (its own environment, a library of the test's own, the shipped packs).
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace library_test {

namespace fs = std::filesystem;

inline fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_library_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// Starts `morphomap ARGS...` with stdout and stderr into `log`.out/.err and `env` ("NAME=VALUE")
/// added; returns its pid.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log,
                   const std::vector<std::string>& env = {}) {
  std::vector<std::string> all{MORPHOMAP_TEST_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    ::dup2(::open((log.string() + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
    ::dup2(::open((log.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

inline int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Result {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `morphomap ARGS...` and waits for it.
inline Result run_morphomap(const std::vector<std::string>& args, const fs::path& dir,
                            const std::vector<std::string>& env = {}) {
  const fs::path log = dir / "last";
  const int code = wait_exit_code(spawn(args, log, env));
  return {code, read_text(log.string() + ".out"), read_text(log.string() + ".err")};
}

}  // namespace library_test
