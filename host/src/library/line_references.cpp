#include "library/line_references.hpp"

#include <memory>
#include <optional>
#include <regex>

#include <nlohmann/json.hpp>

#include "library/entry_insertion.hpp"
#include "library/library_store.hpp"
#include "model_schema.hpp"

namespace morphomap::host::library {

using nlohmann::ordered_json;

namespace {

std::string versions_text(Library& library, const std::string& name) {
  std::string out;
  for (const auto v : library.versions(name)) out += (out.empty() ? "" : ", ") + std::to_string(v);
  return out.empty() ? "no entry of that name" : "its versions: " + out;
}

/// Why `entry` cannot run here: the first pack it needs that is not loaded ("" when none).
std::string missing_pack(const Entry& entry, const PackRegistry& packs) {
  for (const auto& [pack, version] : entry.packs.items())
    if (!packs.find_pack(pack))
      return entry_label(entry.name, entry.version) + " needs pack '" + pack + "' " +
             version.get<std::string>() + ": " + packs.why_not_loaded(pack);
  return "";
}

/// Writes out the line `line`, given as `reference`; returns what went wrong ("" when nothing).
std::string resolve_one(ordered_json& doc, const std::string& line, const std::string& reference,
                        const PackRegistry& packs, std::unique_ptr<Library>& library,
                        const std::filesystem::path& file, ResolvedLines& out) {
  static const std::regex form(R"(([^@\s]+)@([0-9]+))");
  std::smatch m;
  if (!std::regex_match(reference, m, form))
    return "expected an array of steps or a library entry \"ENTRY@VERSION\", got \"" + reference +
           "\"";
  if (!library) library = std::make_unique<Library>(file, false);
  const std::int64_t version = std::stoll(m[2].str());
  const std::optional<Entry> entry = library->find(m[1].str(), version);
  if (!entry)
    return "no entry " + reference + " in the library " + file.string() + " (" +
           versions_text(*library, m[1].str()) + ")";
  if (const std::string why = missing_pack(*entry, packs); !why.empty()) return why;
  doc["lines"][line] = ordered_json::array();
  InsertReport report;
  try {
    report = insert_entry(doc, *entry, {line, "", {}});
  } catch (const InsertError& e) {
    return std::string("cannot use ") + reference + ": " + e.what();
  }
  if (!report.left.empty())
    return reference + " reads outlets this model does not have: " + report.left.front() +
           " (give the model a component of that name, or insert the entry with `library "
           "insert` and wire it)";
  out.lines.push_back({line, entry->name, entry->version, entry->hash});
  return "";
}

}  // namespace

ResolvedLines resolve_line_references(const std::string& model_text, const PackRegistry& packs,
                                      const std::filesystem::path& library_file) {
  ResolvedLines out;
  ordered_json doc = ordered_json::parse(model_text);
  std::unique_ptr<Library> library;  // opened once, only when a line needs it
  std::vector<std::pair<std::string, std::string>> references;
  for (const auto& [line, steps] : doc["lines"].items())
    if (steps.is_string()) references.emplace_back(line, steps.get<std::string>());
  for (const auto& [line, reference] : references) {
    std::string why;
    try {
      why = resolve_one(doc, line, reference, packs, library, library_file, out);
    } catch (const LibraryError& e) {
      why = e.what();
    }
    if (!why.empty()) out.problems.push_back({pointer_below("/lines", line), why});
  }
  out.text = doc.dump();
  return out;
}

LibraryLine write_out_line(ordered_json& doc, const std::string& line, const PackRegistry& packs,
                           const std::filesystem::path& library_file) {
  const auto lines = doc.find("lines");
  if (lines == doc.end() || !lines->is_object() || !lines->contains(line) ||
      !(*lines)[line].is_string())
    throw LibraryError("the model's line '" + line + "' does not name a library entry");
  std::unique_ptr<Library> library;
  ResolvedLines out;
  const std::string reference = (*lines)[line].get<std::string>();
  if (const std::string why = resolve_one(doc, line, reference, packs, library, library_file, out);
      !why.empty())
    throw LibraryError(why);
  return out.lines.front();
}

void install_line_resolver(std::function<std::filesystem::path()> library_file) {
  set_line_resolver([library_file](const std::string& text, const PackRegistry& packs) {
    return resolve_line_references(text, packs, library_file());
  });
}

}  // namespace morphomap::host::library
