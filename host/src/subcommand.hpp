#pragma once
// A subcommand that lives in its own file: `add_<name>_command(app)` declares its options on the
// app and returns it with the function that runs it (returning the process exit code).

#include <functional>
#include <utility>

#include <CLI/CLI.hpp>

namespace morphomap::host {

struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

}  // namespace morphomap::host
