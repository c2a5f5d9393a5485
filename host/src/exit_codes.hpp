#pragma once
// The command's exit codes, one list for every subcommand (README: "Exit codes").

namespace morphomap::host {

enum ExitCode {
  kOk = 0,
  kUsage = 1,
  kBadModel = 2,
  kBadInput = 3,
  kComponentFailed = 4,
  kCheckpoint = 5,
  kSweepIncomplete = 6  // a sweep has cases that failed or have not finished
};

}  // namespace morphomap::host
