#pragma once
// A sweep as a Slurm job array: a batch script with one array task per case (the task index is
// the case's index in the manifest, and the task runs `morphomap sweep run-case DIR INDEX`),
// handed to sbatch. Slurm places, retries and accounts for the tasks; nothing of it is redone here.

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_manifest.hpp"

namespace morphomap::host::sweep {

inline constexpr const char* kBatchScriptFile = "sweep.sbatch";

struct SlurmOptions {
  std::string partition, time, mem;  // empty: the cluster's defaults
};

/// "0-2", "1,3-5": the indices as sbatch's --array takes them.
std::string array_spec(const std::vector<std::size_t>& indices);

/// The batch script for the cases `todo`; the task output goes to DIR/slurm/.
std::string batch_script(const SweepManifest& m, const std::filesystem::path& dir,
                         const std::vector<std::size_t>& todo, const SlurmOptions& options);

/// Runs `sbatch --parsable SCRIPT` and returns the job id; throws SweepError with what sbatch
/// said when it fails or is not installed.
std::string submit_batch_script(const std::filesystem::path& script);

/// How many of the job's array tasks Slurm still has queued or running (squeue); -1 when
/// squeue cannot be asked.
int tasks_in_queue(const std::string& job_id);

}  // namespace morphomap::host::sweep
