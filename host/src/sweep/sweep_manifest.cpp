#include "sweep/sweep_manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap::host::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json summary_json(const RunSummary& s) {
  return {{"frames", s.frames},
          {"last_frame", s.last_frame},
          {"pieces", s.pieces},
          {"torn_links", s.torn_links},
          {"darts", s.darts}};
}

RunSummary summary_from(const Json& j) {
  return {j.at("frames").get<long long>(), j.at("last_frame").get<long long>(),
          j.at("pieces").get<unsigned long long>(), j.at("torn_links").get<unsigned long long>(),
          j.at("darts").get<unsigned long long>()};
}

Json result_json(const CaseResult& r) {
  Json j = {{"status", r.status},
            {"exit_code", r.exit_code},
            {"message", r.message},
            {"seconds", r.seconds}};
  if (r.summary) j["summary"] = summary_json(*r.summary);
  return j;
}

CaseResult result_from(const Json& j) {
  CaseResult r;
  r.status = j.at("status").get<std::string>();
  r.exit_code = j.at("exit_code").get<int>();
  r.message = j.at("message").get<std::string>();
  r.seconds = j.at("seconds").get<double>();
  if (j.contains("summary")) r.summary = summary_from(j.at("summary"));
  return r;
}

Json manifest_json(const SweepManifest& m) {
  Json j;
  j["morphomap_sweep"] = 1;
  j["model"] = m.model.string();
  j["binary"] = m.binary.string();
  j["plugins"] = Json::array();
  for (const auto& p : m.plugin_dirs) j["plugins"].push_back(p.string());
  j["sheet_frames"] = m.sheet_frames;
  j["sheet_size"] = m.sheet_size;
  if (!m.sheet_camera.empty()) j["sheet_camera"] = m.sheet_camera;
  if (!m.slurm_job_id.empty()) j["slurm"] = {{"job_id", m.slurm_job_id}};
  j["cases"] = Json::array();
  for (std::size_t i = 0; i < m.cases.size(); ++i) {
    const auto& c = m.cases[i];
    Json params = Json::object();
    for (const auto& [name, value] : c.params.params) params[name] = value;
    Json entry = {{"index", i}, {"dir", c.dir}, {"params", params}};
    entry.update(result_json(c.result));
    j["cases"].push_back(std::move(entry));
  }
  return j;
}

SweepManifest manifest_from(const Json& j) {
  SweepManifest m;
  m.model = j.at("model").get<std::string>();
  m.binary = j.at("binary").get<std::string>();
  for (const auto& p : j.at("plugins")) m.plugin_dirs.emplace_back(p.get<std::string>());
  m.sheet_frames = j.at("sheet_frames").get<std::string>();
  m.sheet_size = j.at("sheet_size").get<std::string>();
  m.sheet_camera = j.value("sheet_camera", std::string());
  if (j.contains("slurm")) m.slurm_job_id = j.at("slurm").at("job_id").get<std::string>();
  for (const auto& e : j.at("cases")) {
    CaseEntry c;
    for (const auto& [name, value] : e.at("params").items())
      c.params.params.emplace_back(name, value.get<std::string>());
    c.dir = e.at("dir").get<std::string>();
    c.result = result_from(e);
    m.cases.push_back(std::move(c));
  }
  return m;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

std::string csv_row(const std::vector<std::string>& fields) {
  std::string row;
  for (std::size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + csv_field(fields[i]);
  return row + "\n";
}

/// Every parameter any case sets, in the order they first appear.
std::vector<std::string> parameter_columns(const SweepManifest& m) {
  std::vector<std::string> names;
  for (const auto& c : m.cases)
    for (const auto& [name, value] : c.params.params)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

std::vector<std::string> table_row(std::size_t index, const CaseEntry& c,
                                   const std::vector<std::string>& columns) {
  std::vector<std::string> row{std::to_string(index), c.dir};
  for (const auto& name : columns) {
    std::string value;
    for (const auto& [n, v] : c.params.params)
      if (n == name) value = v;
    row.push_back(value);
  }
  const auto& r = c.result;
  row.insert(row.end(), {r.status, std::to_string(r.exit_code), seconds_text(r.seconds)});
  if (r.summary)
    row.insert(row.end(), {std::to_string(r.summary->frames), std::to_string(r.summary->last_frame),
                           std::to_string(r.summary->pieces), std::to_string(r.summary->torn_links),
                           std::to_string(r.summary->darts)});
  else
    row.insert(row.end(), 5, "");
  row.push_back(r.message);
  return row;
}

}  // namespace

std::string case_dir_name(std::size_t index, std::size_t count) {
  const int digits = std::max<int>(3, static_cast<int>(std::to_string(count - 1).size()));
  std::string number = std::to_string(index);
  return "case_" + std::string(static_cast<std::size_t>(digits) - number.size(), '0') + number;
}

std::optional<RunSummary> read_run_summary(const fs::path& run_json) {
  std::ifstream in(run_json);
  if (!in) return std::nullopt;
  try {
    const auto report = Json::parse(in);
    const auto& frames = report.at("frames");
    RunSummary s;
    s.frames = static_cast<long long>(frames.size());
    for (const auto& f : frames)
      s.torn_links += f.at("events").at("unsews").get<unsigned long long>();
    if (!frames.empty()) {
      const auto& last = frames.back();
      s.last_frame = last.at("frame").get<long long>();
      s.darts = last.at("darts").get<unsigned long long>();
      const auto& cells = last.at("cells");  // per dimension, then connected components
      if (!cells.empty()) s.pieces = cells.back().get<unsigned long long>();
    }
    return s;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string case_result_json(const CaseResult& r, int indent) {
  return result_json(r).dump(indent) + "\n";
}

CaseResult parse_case_result(const std::string& json_text, const std::string& where) {
  try {
    return result_from(Json::parse(json_text));
  } catch (const nlohmann::json::exception& e) {
    throw SweepError(where + ": not a case result: " + e.what());
  }
}

void write_manifest(const fs::path& dir, const SweepManifest& m) {
  write_atomically(dir / kManifestFile, manifest_json(m).dump(2) + "\n");
  write_atomically(dir / kTableFile, manifest_table(m));
}

SweepManifest read_manifest(const fs::path& dir) {
  const fs::path file = dir / kManifestFile;
  std::ifstream in(file);
  if (!in)
    throw SweepError(file.string() + " is not found: is " + dir.string() +
                     " a sweep's folder (morphomap sweep MODEL --vary ... --out DIR)?");
  try {
    return manifest_from(Json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw SweepError(file.string() + ": not a sweep manifest: " + e.what());
  }
}

std::string manifest_table(const SweepManifest& m) {
  const auto columns = parameter_columns(m);
  std::vector<std::string> header{"case", "dir"};
  header.insert(header.end(), columns.begin(), columns.end());
  for (const char* name : {"status", "exit_code", "seconds", "frames", "last_frame", "pieces",
                           "torn_links", "darts", "message"})
    header.emplace_back(name);
  std::string table = csv_row(header);
  for (std::size_t i = 0; i < m.cases.size(); ++i)
    table += csv_row(table_row(i, m.cases[i], columns));
  return table;
}

}  // namespace morphomap::host::sweep
