#include "sweep/sweep_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "cli_common.hpp"
#include "sweep/sweep_case_run.hpp"
#include "sweep/sweep_local.hpp"
#include "sweep/sweep_sheet.hpp"
#include "sweep/sweep_slurm.hpp"
#include "sweep/sweep_start.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using namespace sweep;

struct FolderArgs {
  fs::path dir;
  std::size_t index = 0;
  std::string sheet_frames, sheet_size, sheet_camera;
  bool no_sheet = false;
};

/// Each case's case.json into the manifest; a case without one keeps what the manifest said.
void gather_results(SweepManifest& m, const fs::path& dir) {
  for (std::size_t i = 0; i < m.cases.size(); ++i)
    if (auto r = read_case_result(m, dir, i)) m.cases[i].result = *r;
  write_manifest(dir, m);
}

void print_cases(const SweepManifest& m) {
  for (const auto& c : m.cases) {
    std::cout << c.dir << "  " << c.result.status;
    if (c.result.status == "failed")
      std::cout << " (exit " << c.result.exit_code << ": " << c.result.message << ")";
    std::cout << "  " << case_label(c.params) << "\n";
  }
}

int status_command(const FolderArgs& a) {
  SweepManifest m = read_manifest(a.dir);
  gather_results(m, a.dir);
  print_cases(m);
  const SweepCounts n = count_cases(m);
  std::cout << "sweep: " << n.ok << " ok, " << n.failed << " failed, " << n.waiting
            << " not finished, of " << m.cases.size() << "\n";
  if (!m.slurm_job_id.empty()) {
    const int queued = tasks_in_queue(m.slurm_job_id);
    if (queued >= 0)
      std::cout << "slurm: job " << m.slurm_job_id << ", " << queued
                << " task(s) queued or running\n";
  }
  return kOk;
}

int collect_command(const FolderArgs& a) {
  SweepManifest m = read_manifest(a.dir);
  gather_results(m, a.dir);
  // the sheet the sweep was started with, unless said otherwise here
  const SheetOptions sheet =
      sheet_options(a.sheet_frames.empty() ? m.sheet_frames : a.sheet_frames,
                    a.sheet_size.empty() ? m.sheet_size : a.sheet_size,
                    a.sheet_camera.empty() ? m.sheet_camera : a.sheet_camera);
  if (!a.no_sheet) make_sweep_sheet(m, a.dir, sheet, &std::cout);
  return finish_report(m, a.dir);
}

int run_case_command(const FolderArgs& a) {
  const SweepManifest m = read_manifest(a.dir);
  if (a.index >= m.cases.size()) {
    std::cerr << "morphomap sweep run-case: case " << a.index << " is not in " << a.dir.string()
              << " (it has " << m.cases.size() << " cases, 0.." << m.cases.size() - 1 << ")\n";
    return kUsage;
  }
  const CaseResult r = run_case(m, a.dir, a.index);
  std::printf("%s %s %.2f s\n", m.cases[a.index].dir.c_str(), r.status.c_str(), r.seconds);
  if (r.status != "ok") std::cerr << r.message << "\n";
  return r.exit_code == 0 ? kOk : (r.exit_code > 0 ? r.exit_code : kComponentFailed);
}

/// `status DIR`, `collect DIR` and the Slurm task's `run-case DIR INDEX`.
void add_folder_commands(CLI::App& sweep_cmd, std::vector<Subcommand>& out) {
  auto a = std::make_shared<FolderArgs>();
  auto* status = sweep_cmd.add_subcommand("status", "what became of each case of a sweep");
  auto* collect = sweep_cmd.add_subcommand(
      "collect", "read a submitted sweep's results into its manifest and CSV, and make its sheet");
  auto* task = sweep_cmd.add_subcommand("run-case", "run one case (what a Slurm array task does)");
  for (auto* c : {status, collect, task})
    c->add_option("dir", a->dir, "the sweep's folder (its --out)")
        ->required()
        ->check(CLI::ExistingDirectory);
  task->add_option("index", a->index, "the case's index in sweep.json")->required();
  task->group("");  // not for users: the batch script calls it
  collect->add_option("--sheet-frames", a->sheet_frames, "frames of the sheet, A:B:S");
  collect->add_option("--sheet-size", a->sheet_size, "size WxH of each tile of the sheet");
  collect->add_option("--sheet-camera", a->sheet_camera, "a camera file for the sheet");
  collect->add_flag("--no-sheet", a->no_sheet, "no contact sheet");
  out.push_back({status, [a] { return status_command(*a); }});
  out.push_back({collect, [a] { return collect_command(*a); }});
  out.push_back({task, [a] { return run_case_command(*a); }});
}

}  // namespace

Subcommand add_sweep_command(CLI::App& app, const std::vector<fs::path>& plugin_dirs) {
  auto args = std::make_shared<StartArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "many runs of one model: the cases here N at a time or as a Slurm job array");
  cmd->require_subcommand(0, 1);
  add_start_options(*cmd, *args);
  auto folder_commands = std::make_shared<std::vector<Subcommand>>();
  add_folder_commands(*cmd, *folder_commands);
  return {cmd, [args, folder_commands, &plugin_dirs] {
            return with_exit_codes([&] {
              try {
                for (const auto& sub : *folder_commands)
                  if (*sub.app) return sub.run();
                return start_sweep(*args, plugin_dirs);
              } catch (const SweepUsageError& e) {
                std::cerr << "morphomap sweep: " << e.what() << "\n";
                return int{kUsage};
              } catch (const SweepError& e) {
                std::cerr << "morphomap sweep: " << e.what() << "\n";
                return int{kBadInput};
              }
            });
          }};
}

}  // namespace morphomap::host
