#pragma once
// Running a sweep's cases on this machine, N at once, each its own process: a progress line per
// case as it ends, the manifest rewritten after each so a killed sweep leaves what was done.

#include <filesystem>
#include <ostream>
#include <vector>

#include "sweep/sweep_manifest.hpp"

namespace morphomap::host::sweep {

/// Runs the cases `todo` (indices into m.cases) with up to `jobs` at once; a failed case is
/// recorded and the others go on. Progress goes to `log` unless it is null.
void run_cases_locally(SweepManifest& m, const std::filesystem::path& dir,
                       const std::vector<std::size_t>& todo, unsigned jobs, std::ostream* log);

}  // namespace morphomap::host::sweep
