#include "sweep/sweep_slurm.hpp"

#include <sstream>

#include "child_process.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;

/// A word the shell reads back as exactly this text.
std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (const char ch : text) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string array_spec(const std::vector<std::size_t>& indices) {
  std::string spec;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(indices[i]);
    if (j > i) spec += '-' + std::to_string(indices[j]);
    i = j + 1;
  }
  return spec;
}

std::string batch_script(const SweepManifest& m, const fs::path& dir,
                         const std::vector<std::size_t>& todo, const SlurmOptions& options) {
  const fs::path absolute = fs::absolute(dir);
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# A MorphoMap sweep of " << m.model.string() << ", one array task per case: the task\n"
    << "# index is the case's index in " << (absolute / kManifestFile).string() << ".\n"
    << "# Written by morphomap sweep --slurm; morphomap sweep collect DIR reads the results.\n"
    << "#SBATCH --job-name=morphomap-sweep\n"
    << "#SBATCH --array=" << array_spec(todo) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << (absolute / "slurm" / "%A_%a.out").string() << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  if (!options.mem.empty()) s << "#SBATCH --mem=" << options.mem << "\n";
  s << "exec " << shell_quoted(m.binary.string()) << " sweep run-case "
    << shell_quoted(absolute.string()) << " \"$SLURM_ARRAY_TASK_ID\"\n";
  return s.str();
}

std::string submit_batch_script(const fs::path& script) {
  const ChildResult r = run_child({"sbatch", "--parsable", script.string()}, {}, false);
  if (r.exit_code != 0)
    throw SweepError("sbatch " + script.string() + " failed (exit code " +
                     std::to_string(r.exit_code) + "): " + trimmed(r.output) +
                     "\n(--dry-run writes the script without submitting it)");
  // --parsable prints "JOBID" or "JOBID;CLUSTER" as its last line (warnings may come first)
  std::string line, last;
  std::istringstream lines(r.output);
  while (std::getline(lines, line))
    if (!trimmed(line).empty()) last = trimmed(line);
  return last.substr(0, last.find(';'));
}

int tasks_in_queue(const std::string& job_id) {
  const ChildResult r =
      run_child({"squeue", "--noheader", "--array", "--jobs", job_id, "--format=%i"}, {}, false);
  if (r.exit_code != 0) return -1;
  int tasks = 0;
  std::string line;
  std::istringstream lines(r.output);
  while (std::getline(lines, line))
    if (!trimmed(line).empty()) ++tasks;
  return tasks;
}

}  // namespace morphomap::host::sweep
