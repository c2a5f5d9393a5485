#pragma once
// One case of a sweep, run as its own process: `morphomap run MODEL --out DIR/case_NNN --set ...`
// with what it prints kept in case_NNN/log.txt and what became of it in case_NNN/case.json. The
// local runner calls this from its worker threads and a Slurm array task through `morphomap
// sweep run-case`, so each case's result is a file of its own and no two processes write one.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_manifest.hpp"

namespace morphomap::host::sweep {

inline constexpr const char* kCaseResultFile = "case.json";
inline constexpr const char* kCaseLogFile = "log.txt";

/// The command line that runs case `index`.
std::vector<std::string> case_command(const SweepManifest& m, const std::filesystem::path& dir,
                                      std::size_t index);

/// Runs case `index` afresh (its folder emptied first), writes its log.txt and case.json and
/// returns the result.
CaseResult run_case(const SweepManifest& m, const std::filesystem::path& dir, std::size_t index);

/// case.json of case `index`, if it has one.
std::optional<CaseResult> read_case_result(const SweepManifest& m, const std::filesystem::path& dir,
                                           std::size_t index);

/// A case is complete when its case.json says ok and its run.json is there: only these are kept
/// by --resume.
bool case_complete(const SweepManifest& m, const std::filesystem::path& dir, std::size_t index);

/// The line that says why a run failed: run.json's failure message, else the last line the run
/// printed that starts with "morphomap", else its last line.
std::string failure_message(const std::string& output, const std::filesystem::path& run_json);

}  // namespace morphomap::host::sweep
