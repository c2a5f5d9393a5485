#pragma once
// A model's lines given as "ENTRY@VERSION": each is written out from the library as `library
// insert` would (no prefix, ports wired by name), so validate, run and the studio load the
// model with the entry's components and steps, and run.json records which entry it was.

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "morphomap/host/model.hpp"

namespace morphomap::host::library {

/// The model text with its entry lines written out from the library in `library_file`, or the
/// problems at each such line: no library, no such entry or version, a whole-model entry, a pack
/// it needs that is not loaded, a component name the model has too, a port left unwired.
ResolvedLines resolve_line_references(const std::string& model_text, const PackRegistry& packs,
                                      const std::filesystem::path& library_file);

/// Writes out the line `line` of `doc`, given there as "ENTRY@VERSION", from the library in
/// `library_file` (as resolve_line_references does, into the document itself); returns what
/// recorded it. Throws LibraryError saying why when it cannot.
LibraryLine write_out_line(nlohmann::ordered_json& doc, const std::string& line,
                           const PackRegistry& packs, const std::filesystem::path& library_file);

/// Installs resolve_line_references for every model loaded from now on (set_line_resolver), with
/// the library `library_file()` names when a model needs it.
void install_line_resolver(std::function<std::filesystem::path()> library_file);

}  // namespace morphomap::host::library
