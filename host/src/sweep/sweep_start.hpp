#pragma once
// Starting (or resuming) a sweep: the cases from the arguments, the folder and its manifest, then
// the cases run here or submitted to Slurm; and the closing report every way of running ends with.

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sweep/sweep_manifest.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_slurm.hpp"

namespace morphomap::host::sweep {

struct StartArgs {
  std::filesystem::path model, out, cases_file;
  std::vector<std::string> vary;
  int seeds = 0;
  std::string seed_param;
  unsigned jobs = 0;  // 0: the core count
  bool resume = false, slurm = false, dry_run = false, no_sheet = false;
  SlurmOptions slurm_options;
  std::string sheet_frames, sheet_size;  // --sheet-frames A:B:S, --sheet-size WxH
  std::string sheet_camera;              // --sheet-camera FILE
  SheetOptions sheet;                    // made of them
};

void add_start_options(CLI::App& cmd, StartArgs& args);

/// Throws SweepUsageError for arguments that do not make a sweep, SweepError for a folder that
/// cannot be resumed.
int start_sweep(StartArgs& args, const std::vector<std::filesystem::path>& plugin_dirs);

struct SweepCounts {
  std::size_t ok = 0, failed = 0, waiting = 0;  // waiting: pending, submitted or running
};
SweepCounts count_cases(const SweepManifest& m);

/// Says how many cases ended how and where the files are; the exit code: 0 when every case is
/// ok, kSweepIncomplete otherwise.
int finish_report(const SweepManifest& m, const std::filesystem::path& dir);

}  // namespace morphomap::host::sweep
