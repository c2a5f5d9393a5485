#pragma once
// Spec + snippet -> C++ (the generation gap): the generated files are rewritten on every build and
// never edited; the snippet is the author's and is only ever read.

#include <filesystem>
#include <string>
#include <vector>

#include "morphomap/codegen/spec_reader.hpp"

namespace morphomap::codegen {

/// The parts of a snippet. Without section markers the whole file is the body of process.
///   // @members   state kept across frames (inside the class)
///   // @helpers   functions and types at namespace scope, before process
///   // @process   the body of process
struct Snippet {
  std::string members, helpers, body;
  int members_line = 1, helpers_line = 1, body_line = 1;  // where each part starts in the file
  // Checkpoints (docs/design/0007-checkpoint-and-resume.md): @save / @load write and read what the
  // members keep between frames; @stateless says a fresh instance behaves the same (its text is
  // a comment saying why).
  std::string save, load;
  int save_line = 1, load_line = 1;
  bool has_save = false, has_load = false, has_stateless = false;
  std::filesystem::path file;
};
Snippet read_snippet(const std::filesystem::path& file);

struct GeneratedComponent {
  std::string header;  // <Name>.generated.hpp
  std::string source;  // <Name>.generated.cpp
};
GeneratedComponent generate_component(const SpecFile& spec, const Snippet& snippet, const std::string& pack);

/// The pack's registration unit: includes every component header and defines the pack.
std::string generate_pack(const std::string& pack, const std::string& version, const std::vector<SpecFile>& specs);

/// The namespace generated classes of `pack` live in.
std::string pack_namespace(const std::string& pack);

/// Writes `text` to `file` unless it already holds exactly that (keeps timestamps, avoids rebuilds).
void write_if_changed(const std::filesystem::path& file, const std::string& text);

}  // namespace morphomap::codegen
