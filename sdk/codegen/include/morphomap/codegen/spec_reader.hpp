#pragma once
// Reading component specs (XML or JSON, equivalent forms; docs/components/spec-format.md).
// A malformed spec is reported with the file, the line (XML) or JSON pointer, and what was expected.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphomap/component/spec.hpp"

namespace morphomap::codegen {

class SpecError : public std::runtime_error {
 public:
  SpecError(std::string file, std::string where, std::string what)
      : std::runtime_error(file + ":" + where + ": " + what), file_(std::move(file)), where_(std::move(where)) {}
  const std::string& file() const { return file_; }
  /// "12" (a line of an XML file) or "/params/0/min" (a JSON pointer)
  const std::string& where() const { return where_; }

 private:
  std::string file_, where_;
};

/// A port type that a pack defines itself: its C++ type and the header declaring it.
struct CustomPortType {
  std::string name;     // "mypack.blob"
  std::string cpp;      // "mypack::Blob"
  std::string include;  // "blob.hpp"
};

struct SpecFile {
  ComponentSpec spec;
  std::vector<CustomPortType> custom_types;  // those used by this spec's ports
  std::filesystem::path file;
};

SpecFile read_spec_file(const std::filesystem::path& file);
SpecFile read_spec_xml(const std::string& text, const std::string& file);
SpecFile read_spec_json(const std::string& text, const std::string& file);

}  // namespace morphomap::codegen
