#include "sweep/sweep_start.hpp"

#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "sweep/sweep_case_run.hpp"
#include "sweep/sweep_local.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;

std::vector<SweepCase> cases_from_args(const StartArgs& a) {
  if (!a.cases_file.empty()) {
    if (!a.vary.empty() || a.seeds > 0)
      throw SweepUsageError("--cases lists every case: give it without --vary or --seeds");
    return cases_from_file(a.cases_file);
  }
  if (a.vary.empty() && a.seeds == 0)
    throw SweepUsageError(
        "give the cases: --vary instance.param=V1,V2,... (repeatable), "
        "--seeds N with --seed-param, or --cases FILE.json");
  std::vector<VariedParam> varied;
  for (const auto& v : a.vary) varied.push_back(parse_vary(v));
  return cartesian_cases(varied, a.seeds, a.seed_param);
}

SweepManifest new_manifest(const StartArgs& a, const std::vector<fs::path>& plugin_dirs) {
  if (a.model.empty())
    throw SweepUsageError("give the model file: morphomap sweep MODEL --vary ...");
  SweepManifest m;
  m.model = fs::absolute(a.model).lexically_normal();
  m.binary = fs::read_symlink("/proc/self/exe");
  for (const auto& p : plugin_dirs) m.plugin_dirs.push_back(fs::absolute(p).lexically_normal());
  m.sheet_frames = a.sheet_frames;
  m.sheet_size = a.sheet_size;
  m.sheet_camera = a.sheet.camera.string();
  const auto cases = cases_from_args(a);
  for (std::size_t i = 0; i < cases.size(); ++i)
    m.cases.push_back({cases[i], case_dir_name(i, cases.size()), {}});
  return m;
}

/// --resume takes the cases from the manifest; cases given again must be the same ones.
void check_same_cases(const StartArgs& a, const SweepManifest& m) {
  if (!a.model.empty() && fs::absolute(a.model).lexically_normal() != m.model)
    throw SweepUsageError("--resume " + a.out.string() + ": the sweep is of " + m.model.string() +
                          ", not " + a.model.string());
  if (a.vary.empty() && a.seeds == 0 && a.cases_file.empty()) return;
  const auto cases = cases_from_args(a);
  bool same = cases.size() == m.cases.size();
  for (std::size_t i = 0; same && i < cases.size(); ++i)
    same = cases[i].params == m.cases[i].params.params;
  if (!same)
    throw SweepUsageError("--resume " + a.out.string() +
                          ": these are not the sweep's cases; give none (they are in " +
                          kManifestFile + ") or start another sweep in another --out");
}

void check_options(StartArgs& a) {
  if (a.out.empty()) throw SweepUsageError("give the sweep's folder: --out DIR");
  if (!a.slurm && (a.dry_run || !a.slurm_options.partition.empty() ||
                   !a.slurm_options.time.empty() || !a.slurm_options.mem.empty()))
    throw SweepUsageError("--dry-run, --partition, --time and --mem are for --slurm");
  a.sheet = sheet_options(a.sheet_frames, a.sheet_size, a.sheet_camera);
}

std::vector<std::size_t> incomplete_cases(const SweepManifest& m, const fs::path& dir) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < m.cases.size(); ++i)
    if (!case_complete(m, dir, i)) todo.push_back(i);
  return todo;
}

int submit_to_slurm(SweepManifest& m, const fs::path& dir, const std::vector<std::size_t>& todo,
                    const StartArgs& a) {
  for (const auto i : todo) m.cases[i].result = CaseResult{"submitted", -1, {}, 0, std::nullopt};
  fs::create_directories(dir / "slurm");
  const fs::path script = dir / kBatchScriptFile;
  write_atomically(script, batch_script(m, dir, todo, a.slurm_options));
  fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
  write_manifest(dir, m);
  if (a.dry_run) {
    std::cout << "sweep: wrote " << script.string() << " (" << todo.size()
              << " array task(s)); submit it with: sbatch " << script.string() << "\n";
    return kOk;
  }
  m.slurm_job_id = submit_batch_script(script);
  write_manifest(dir, m);
  std::cout << "sweep: submitted job " << m.slurm_job_id << " (" << todo.size()
            << " array task(s)); when it is done: morphomap sweep collect " << dir.string() << "\n";
  return kOk;
}

void make_sheet_or_say_why(const SweepManifest& m, const fs::path& dir, const SheetOptions& o) {
  try {
    make_sweep_sheet(m, dir, o, &std::cout);
  } catch (const std::exception& e) {  // the runs are done; a sheet that fails does not undo them
    std::cerr << "morphomap sweep: no contact sheet: " << e.what() << "\n";
  }
}

}  // namespace

void add_start_options(CLI::App& cmd, StartArgs& a) {
  cmd.add_option("model", a.model, "the model file (JSON)")->check(CLI::ExistingFile);
  cmd.add_option("--out", a.out,
                 "the sweep's folder: a run folder per case, sweep.json, sweep.csv, sheet.png");
  cmd.add_option("--vary", a.vary,
                 "instance.param=V1,V2,...: one case per value, the cartesian product over all "
                 "--vary (repeatable)");
  cmd.add_option("--seeds", a.seeds, "each case N times, with --seed-param = 1, 2, .., N")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--seed-param", a.seed_param, "the instance.param that --seeds sets");
  cmd.add_option("--cases", a.cases_file,
                 "a JSON array of cases, each {\"instance.param\": value, ...}")
      ->check(CLI::ExistingFile);
  cmd.add_option("--jobs,-j", a.jobs, "cases run at once here (default: the core count)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--resume", a.resume, "run only the cases of --out DIR that are not complete");
  cmd.add_flag("--slurm", a.slurm,
               "submit the cases as a Slurm job array (sbatch) instead of running them here");
  cmd.add_option("--partition", a.slurm_options.partition, "Slurm partition");
  cmd.add_option("--time", a.slurm_options.time, "Slurm time limit of each case (e.g. 00:30:00)");
  cmd.add_option("--mem", a.slurm_options.mem, "Slurm memory of each case (e.g. 4G)");
  cmd.add_flag("--dry-run", a.dry_run, "with --slurm: write the batch script, do not submit it");
  cmd.add_option("--sheet-frames", a.sheet_frames,
                 "frames of the contact sheet, A:B:S (default: five spread over the run)");
  cmd.add_option("--sheet-size", a.sheet_size,
                 "size WxH of each tile of the contact sheet (default: 240x160)");
  cmd.add_option("--sheet-camera", a.sheet_camera,
                 "a camera file for the contact sheet, as render --camera (default: auto)");
  cmd.add_flag("--no-sheet", a.no_sheet, "no contact sheet");
}

int start_sweep(StartArgs& a, const std::vector<fs::path>& plugin_dirs) {
  check_options(a);
  SweepManifest m;
  std::vector<std::size_t> todo;
  if (a.resume) {
    m = read_manifest(a.out);
    check_same_cases(a, m);
    a.sheet = sheet_options(a.sheet_frames.empty() ? m.sheet_frames : a.sheet_frames,
                            a.sheet_size.empty() ? m.sheet_size : a.sheet_size,
                            a.sheet_camera.empty() ? m.sheet_camera : a.sheet_camera);
    for (std::size_t i = 0; i < m.cases.size(); ++i)  // a killed sweep's manifest may lag behind
      if (auto r = read_case_result(m, a.out, i)) m.cases[i].result = *r;
    todo = incomplete_cases(m, a.out);
  } else {
    if (fs::exists(a.out / kManifestFile))
      throw SweepUsageError(a.out.string() +
                            " already holds a sweep: --resume completes it, or "
                            "give another --out");
    m = new_manifest(a, plugin_dirs);
    fs::create_directories(a.out);
    for (std::size_t i = 0; i < m.cases.size(); ++i) todo.push_back(i);
  }
  if (a.slurm) {
    if (todo.empty()) return finish_report(m, a.out);
    return submit_to_slurm(m, a.out, todo, a);
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  run_cases_locally(m, a.out, todo, a.jobs > 0 ? a.jobs : cores, &std::cout);
  if (!a.no_sheet) make_sheet_or_say_why(m, a.out, a.sheet);
  return finish_report(m, a.out);
}

SweepCounts count_cases(const SweepManifest& m) {
  SweepCounts n;
  for (const auto& c : m.cases) {
    if (c.result.status == "ok")
      ++n.ok;
    else if (c.result.status == "failed")
      ++n.failed;
    else
      ++n.waiting;
  }
  return n;
}

int finish_report(const SweepManifest& m, const fs::path& dir) {
  const SweepCounts n = count_cases(m);
  std::cout << "sweep: " << n.ok << " of " << m.cases.size() << " case(s) ok";
  if (n.failed) std::cout << ", " << n.failed << " failed";
  if (n.waiting) std::cout << ", " << n.waiting << " not finished";
  std::cout << "; " << (dir / kManifestFile).string() << ", " << (dir / kTableFile).string()
            << "\n";
  return n.ok == m.cases.size() ? int{kOk} : int{kSweepIncomplete};
}

}  // namespace morphomap::host::sweep
