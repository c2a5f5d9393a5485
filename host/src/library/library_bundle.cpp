#include "library/library_bundle.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace morphomap::host::library {

using nlohmann::json;

json bundle_json(const std::vector<Entry>& entries) {
  json out = {{"morphomap_library_bundle", kBundleFormatVersion}, {"entries", json::array()}};
  for (const auto& e : entries) out["entries"].push_back(entry_json(e));
  return out;
}

namespace {

[[noreturn]] void refuse(const std::filesystem::path& file,
                         const std::vector<std::string>& problems) {
  std::string text = file.string() + ": not imported, " + std::to_string(problems.size()) +
                     (problems.size() == 1 ? " problem" : " problems");
  for (const auto& p : problems) text += "\n  " + p;
  throw BundleError(text);
}

json parse_bundle(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BundleError(file.string() + ": cannot open the bundle");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 2e308
    refuse(file, {std::string("/: not valid JSON: ") + e.what()});
  }
}

void check_format(const json& doc, std::vector<std::string>& problems) {
  if (!doc.is_object()) {
    problems.push_back("/: a bundle is a JSON object {\"morphomap_library_bundle\": 1, ...}");
    return;
  }
  const auto version = doc.find("morphomap_library_bundle");
  if (version == doc.end())
    problems.push_back(
        "/morphomap_library_bundle: missing: this is not a MorphoMap library "
        "bundle (`morphomap library export` writes them)");
  else if (*version != kBundleFormatVersion)
    problems.push_back("/morphomap_library_bundle: bundle format " + version->dump() +
                       " is not one this MorphoMap reads (" + std::to_string(kBundleFormatVersion) +
                       ")");
  if (!doc.contains("entries") || !doc["entries"].is_array())
    problems.push_back("/entries: expected an array of entries");
}

}  // namespace

std::vector<Entry> read_bundle(const std::filesystem::path& file) {
  const json doc = parse_bundle(file);
  std::vector<std::string> problems;
  check_format(doc, problems);
  if (!problems.empty()) refuse(file, problems);
  std::vector<Entry> entries;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < doc["entries"].size(); ++i) {
    const std::string pointer = "/entries/" + std::to_string(i);
    Entry e = entry_from_json(doc["entries"][i], pointer, problems);
    if (!e.name.empty() && e.version > 0 && !seen.insert(entry_label(e.name, e.version)).second)
      problems.push_back(pointer + ": " + entry_label(e.name, e.version) +
                         " is in the bundle twice");
    entries.push_back(std::move(e));
  }
  if (!problems.empty()) refuse(file, problems);
  return entries;
}

}  // namespace morphomap::host::library
