#pragma once
// sweep.json, the manifest of a sweep: the model, the cases with their parameters, and what
// became of each (status, exit code, message, time, the run's summary numbers); sweep.csv, the
// same as a table for a spreadsheet. The manifest is written only by the process that drives
// the sweep (or collects it); a case's own result is its case.json (sweep_case_run.hpp).

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/sweep_cases.hpp"

namespace morphomap::host::sweep {

/// A sweep folder that cannot be read (no or a broken sweep.json); the message names the file.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kManifestFile = "sweep.json";
inline constexpr const char* kTableFile = "sweep.csv";

/// What run.json says of a run, in the few numbers one compares cases by.
struct RunSummary {
  long long frames = 0;               // frames run
  long long last_frame = 0;           // the number of the last one
  unsigned long long pieces = 0;      // connected components at the last frame
  unsigned long long torn_links = 0;  // unsews over the whole run
  unsigned long long darts = 0;       // at the last frame
};

/// Of a case: "pending" (not run), "submitted" (handed to Slurm), "ok" or "failed".
struct CaseResult {
  std::string status = "pending";
  int exit_code = -1;  // of `morphomap run`; -1 when it did not exit normally or never ran
  std::string message;
  double seconds = 0;
  std::optional<RunSummary> summary;
};

struct CaseEntry {
  SweepCase params;
  std::string dir;  // relative to the sweep folder: case_000, ...
  CaseResult result;
};

struct SweepManifest {
  std::filesystem::path model;   // absolute
  std::filesystem::path binary;  // the morphomap that runs the cases, absolute
  std::vector<std::filesystem::path> plugin_dirs;
  std::string sheet_frames;  // --sheet-frames A:B:S; empty: chosen from the runs
  std::string sheet_size;    // --sheet-size WxH of a tile; empty: the default
  std::string sheet_camera;  // --sheet-camera FILE, absolute; empty: the auto camera
  std::vector<CaseEntry> cases;
  std::string slurm_job_id;  // empty unless submitted
};

/// case_000, case_001, ...: the folder of case i, sorting in case order.
std::string case_dir_name(std::size_t index, std::size_t count);

/// The summary numbers of a run.json; nullopt when it is missing or not a run report.
std::optional<RunSummary> read_run_summary(const std::filesystem::path& run_json);

/// CaseResult as JSON and back (case.json and the manifest's entries share it).
std::string case_result_json(const CaseResult& r, int indent);
CaseResult parse_case_result(const std::string& json_text, const std::string& where);

/// Writes DIR/sweep.json and DIR/sweep.csv, each atomically.
void write_manifest(const std::filesystem::path& dir, const SweepManifest& m);
/// Throws SweepError naming DIR/sweep.json.
SweepManifest read_manifest(const std::filesystem::path& dir);

/// The CSV: a header row (case, dir, each parameter, status, exit_code, seconds, frames,
/// last_frame, pieces, torn_links, darts, message), then one row per case (RFC 4180 quoting).
std::string manifest_table(const SweepManifest& m);

}  // namespace morphomap::host::sweep
