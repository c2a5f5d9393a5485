#pragma once
// A pack build's problems read out of what the compiler, morphomap-codegen and CMake printed:
// `file:line:column: severity: message` (gcc, clang), `morphomap-codegen: file:line: message` and
// `CMake Error at file:line (command):`, with paths made relative to the pack's folder.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace morphomap::host {

struct BuildDiagnostic {
  std::string file;  // relative to the pack folder when inside it, else as printed
  int line = 0;
  int column = 0;        // 0 when the tool gives none (codegen, CMake)
  std::string severity;  // error, warning or note
  std::string message;
  bool operator==(const BuildDiagnostic&) const = default;
};

/// Every diagnostic in `output`, in order, each once. Notes outside `pack_dir` (the SDK's and the
/// standard library's headers) are left out; errors and warnings never are.
std::vector<BuildDiagnostic> parse_build_output(std::string_view output,
                                                const std::filesystem::path& pack_dir);

/// `file:line:column: severity: message` (`file:line: ...` without a column).
std::string format_diagnostic(const BuildDiagnostic& d);

/// A JSON list of {file, line, column, severity, message}.
std::string diagnostics_json(const std::vector<BuildDiagnostic>& diagnostics);

}  // namespace morphomap::host
