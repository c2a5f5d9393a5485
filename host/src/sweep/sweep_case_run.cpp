#include "sweep/sweep_case_run.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run_report_failure(const fs::path& run_json) {
  std::ifstream in(run_json);
  if (!in) return {};
  try {
    const auto report = nlohmann::json::parse(in);
    if (report.contains("failure")) return report["failure"].at("message").get<std::string>();
  } catch (const nlohmann::json::exception&) {
  }
  return {};
}

std::string run_report_status(const fs::path& run_json) {
  std::ifstream in(run_json);
  if (!in) return {};
  try {
    return nlohmann::json::parse(in).at("status").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

}  // namespace

std::vector<std::string> case_command(const SweepManifest& m, const fs::path& dir,
                                      std::size_t index) {
  const auto& c = m.cases.at(index);
  std::vector<std::string> argv{m.binary.string()};
  for (const auto& p : m.plugin_dirs) argv.insert(argv.end(), {"--plugins", p.string()});
  argv.insert(argv.end(), {"run", m.model.string(), "--out", (dir / c.dir).string(), "--quiet"});
  for (const auto& [name, value] : c.params.params)
    argv.insert(argv.end(), {"--set", name + "=" + value});
  return argv;
}

std::string failure_message(const std::string& output, const fs::path& run_json) {
  if (auto message = run_report_failure(run_json); !message.empty()) return message;
  // the last "morphomap: ..." line with the indented lines that detail it, else the last line
  std::istringstream lines(output);
  std::string line, last, ours;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.starts_with("morphomap"))
      ours = line;
    else if (!ours.empty() && (line[0] == ' ' || line[0] == '\t'))
      ours += "; " + line.substr(line.find_first_not_of(" \t"));
  }
  return ours.empty() ? last : ours;
}

CaseResult run_case(const SweepManifest& m, const fs::path& dir, std::size_t index) {
  const fs::path case_dir = dir / m.cases.at(index).dir;
  fs::remove_all(case_dir);  // a case killed part way starts again from nothing
  fs::create_directories(case_dir);
  const auto start = std::chrono::steady_clock::now();
  const ChildResult child = run_child(case_command(m, dir, index), {}, false);
  CaseResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exit_code = child.exit_code;
  const fs::path run_json = case_dir / "run.json";
  const bool ok = child.exit_code == 0 && run_report_status(run_json) == "ok";
  r.status = ok ? "ok" : "failed";
  if (!ok) {
    r.message = failure_message(child.output, run_json);
    if (r.message.empty())
      r.message =
          "morphomap run ended without a word (exit code " + std::to_string(child.exit_code) + ")";
  }
  r.summary = read_run_summary(run_json);
  write_atomically(case_dir / kCaseLogFile, child.output);
  write_atomically(case_dir / kCaseResultFile, case_result_json(r, 2));
  return r;
}

std::optional<CaseResult> read_case_result(const SweepManifest& m, const fs::path& dir,
                                           std::size_t index) {
  const fs::path file = dir / m.cases.at(index).dir / kCaseResultFile;
  if (!fs::exists(file)) return std::nullopt;
  return parse_case_result(read_text(file), file.string());
}

bool case_complete(const SweepManifest& m, const fs::path& dir, std::size_t index) {
  const auto r = read_case_result(m, dir, index);
  return r && r->status == "ok" && run_report_status(dir / m.cases[index].dir / "run.json") == "ok";
}

}  // namespace morphomap::host::sweep
