#include "build_diagnostics.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

namespace morphomap::host {

namespace fs = std::filesystem;

namespace {

std::string strip_colours(const std::string& line) {
  static const std::regex escape("\x1b\\[[0-9;]*[mK]");
  return std::regex_replace(line, escape, "");
}

std::string relative_to(const std::string& file, const fs::path& dir) {
  const fs::path path = fs::path(file).lexically_normal();
  if (!path.is_absolute() || dir.empty()) return path.string();
  const fs::path rel = path.lexically_relative(fs::absolute(dir).lexically_normal());
  if (rel.empty() || *rel.begin() == "..") return path.string();
  return rel.string();
}

std::string severity_of(const std::string& word) {
  return word == "fatal error" ? "error" : word;
}

/// gcc and clang: `file:line:column: severity: message` (column optional).
std::optional<BuildDiagnostic> compiler_line(const std::string& line) {
  static const std::regex re(
      R"(^(.+?):([0-9]+):(?:([0-9]+):)? (fatal error|error|warning|note): (.*)$)");
  std::smatch m;
  if (!std::regex_match(line, m, re)) return std::nullopt;
  return BuildDiagnostic{m[1], std::stoi(m[2]), m[3].matched ? std::stoi(m[3]) : 0,
                         severity_of(m[4]), m[5]};
}

/// morphomap-codegen: `morphomap-codegen: file:line: message`.
std::optional<BuildDiagnostic> codegen_line(const std::string& line) {
  static const std::regex re(R"(^morphomap-codegen: (.+?):([0-9]+): (.*)$)");
  std::smatch m;
  if (!std::regex_match(line, m, re)) return std::nullopt;
  return BuildDiagnostic{m[1], std::stoi(m[2]), 0, "error", m[3]};
}

/// CMake: `CMake Error at file:line (command):`, the message on the indented lines after it.
std::optional<BuildDiagnostic> cmake_line(const std::string& line) {
  static const std::regex re(R"(^CMake (Error|Warning)(?: \(dev\))? at (.+?):([0-9]+) \((.*)\):$)");
  std::smatch m;
  if (!std::regex_match(line, m, re)) return std::nullopt;
  return BuildDiagnostic{m[2], std::stoi(m[3]), 0, m[1] == "Error" ? "error" : "warning",
                         m[4].str() + ":"};
}

bool inside(const std::string& relative) {
  return !fs::path(relative).is_absolute();
}

}  // namespace

std::vector<BuildDiagnostic> parse_build_output(std::string_view output, const fs::path& pack_dir) {
  std::vector<BuildDiagnostic> found;
  std::istringstream in{std::string(output)};
  std::optional<BuildDiagnostic> cmake_open;  // a CMake message still taking its indented lines
  for (std::string raw; std::getline(in, raw);) {
    const std::string line = strip_colours(raw);
    if (cmake_open && line.starts_with("  ") && line.find_first_not_of(' ') != std::string::npos) {
      cmake_open->message += " " + line.substr(line.find_first_not_of(' '));
      continue;
    }
    if (cmake_open && !(line.empty() && cmake_open->message.ends_with(":"))) {
      found.push_back(*cmake_open);
      cmake_open.reset();
    }
    if (auto d = cmake_line(line)) {
      d->file = relative_to(d->file, pack_dir);
      cmake_open = d;
      continue;
    }
    auto d = codegen_line(line);
    if (!d) d = compiler_line(line);
    if (!d) continue;
    d->file = relative_to(d->file, pack_dir);
    if (d->severity == "note" && !inside(d->file)) continue;
    if (std::find(found.begin(), found.end(), *d) == found.end()) found.push_back(*d);
  }
  if (cmake_open) found.push_back(*cmake_open);
  return found;
}

std::string format_diagnostic(const BuildDiagnostic& d) {
  std::string where = d.file + ":" + std::to_string(d.line);
  if (d.column > 0) where += ":" + std::to_string(d.column);
  return where + ": " + d.severity + ": " + d.message;
}

std::string diagnostics_json(const std::vector<BuildDiagnostic>& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : diagnostics)
    list.push_back({{"file", d.file},
                    {"line", d.line},
                    {"column", d.column},
                    {"severity", d.severity},
                    {"message", d.message}});
  return list.dump(2);
}

}  // namespace morphomap::host
