#pragma once
// Running a program with an argument vector (no shell: a path with spaces or quotes is one
// argument) and collecting what it prints on stdout and stderr, interleaved as printed.

#include <string>
#include <vector>

namespace morphomap::host {

struct ChildResult {
  int exit_code = -1;  // -1 when it could not start or did not exit normally
  std::string output;  // stdout and stderr
};

/// Runs argv[0] (looked up on PATH when it has no '/') with argv[1..], its environment this
/// process's plus `extra_env` ("NAME=VALUE", which win), and waits for it. `echo` copies every
/// byte it prints to stderr as it comes.
ChildResult run_child(const std::vector<std::string>& argv,
                      const std::vector<std::string>& extra_env, bool echo);

}  // namespace morphomap::host
