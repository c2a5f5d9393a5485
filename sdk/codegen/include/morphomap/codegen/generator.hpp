#pragma once
// Spec -> C++ (the generation gap, docs/design/0018-snippets-as-cpp.md): the generated base class
// is rewritten on every build and never edited; the snippet, an ordinary C++ file deriving from it,
// is the author's, compiled as written and only ever read (to check its form) by the generator.

#include <filesystem>
#include <string>
#include <vector>

#include "morphomap/codegen/spec_reader.hpp"

namespace morphomap::codegen {

/// Checks that the snippet `file` of `component` is in the current form (a C++ file that includes
/// "<component>.generated.hpp" and ends with MORPHOMAP_COMPONENT): a SpecError at the line of an
/// old-form section marker (// @process, @members, @helpers, @save, @load, @stateless), saying how
/// to convert it. The snippet's text never reaches the generated code.
void check_snippet(const std::filesystem::path& file, const std::string& component);

/// What a spec generates: the base class the snippet derives from, and its out-of-line parts. Both
/// depend on the spec only, so editing a snippet recompiles the snippet alone.
struct GeneratedComponent {
  std::string
      header;  // <Name>.generated.hpp: class <Name>Base (Params, Inlets, Outlets, state accessors)
  std::string
      source;  // <Name>.generated.cpp: spec(), make_outlets(), make_inlet_defaults(), process()
};
GeneratedComponent generate_component(const SpecFile& spec, const std::string& pack);

/// A name the snippet of a spec can use in execute(): what the generated base declares.
struct ScopeName {
  std::string name;      // "param.gain", "in.cells", "out.count", "gmap()", "context()"
  std::string cpp_type;  // "double", "const morphomap::Cells&", "morphomap::GMap&"
  std::string kind;      // "param", "inlet", "outlet", "state" or "sdk"
  std::string doc;
};
/// Every name in scope in the snippet's execute for this spec, in the order of the generated
/// header: the parameters, inlets and outlets, then the state accessors and context(). The studio's
/// snippet editor lists them; writing-a-component.md describes the same.
std::vector<ScopeName> snippet_scope(const SpecFile& spec);

/// The pack's registration unit: includes every component header and defines the pack.
std::string generate_pack(const std::string& pack, const std::string& version,
                          const std::vector<SpecFile>& specs);

/// The namespace generated classes of `pack` live in.
std::string pack_namespace(const std::string& pack);

/// Writes `text` to `file` unless it already holds exactly that (keeps timestamps, avoids
/// rebuilds).
void write_if_changed(const std::filesystem::path& file, const std::string& text);

}  // namespace morphomap::codegen
