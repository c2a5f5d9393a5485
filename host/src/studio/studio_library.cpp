#include "studio/studio_library.hpp"

#include <cctype>
#include <utility>

#include "library/entry_extraction.hpp"
#include "library/library_store.hpp"
#include "library/line_walk.hpp"

namespace morphomap::host::studio {

namespace fs = std::filesystem;
using library::Entry;
using nlohmann::json;

StudioLibrary::StudioLibrary(fs::path file, fs::path model_file)
    : file_(std::move(file)), model_file_(std::move(model_file)) {}

StudioLibrary::~StudioLibrary() = default;

library::Library& StudioLibrary::open() {
  if (!enabled())
    throw library::LibraryError("this studio has no library (it was started with --no-library)");
  if (!library_) library_ = std::make_unique<library::Library>(file_, true);
  return *library_;
}

std::string StudioLibrary::draft_prefix() const {
  if (model_file_.empty()) return "untitled";
  const std::string folder = model_file_.parent_path().filename().string();
  std::string prefix = (folder.empty() ? "" : folder + "/") + model_file_.stem().string();
  for (char& c : prefix)  // an entry's name has no '@' and no spaces ("my model.json")
    if (c == '@' || std::isspace(static_cast<unsigned char>(c))) c = '_';
  return prefix;
}

namespace {

/// What a line is in the text: its steps and the declarations of the components they name. Two
/// texts with the same key have the same line, whether or not the model is valid.
std::string line_key(const json& doc, const json& steps) {
  json key = {{"steps", steps}, {"components", json::object()}};
  const auto components = doc.find("components");
  if (components != doc.end() && components->is_object())
    for (const auto& name : library::line_members(steps))
      if (const auto decl = components->find(name); decl != components->end())
        key["components"][name] = *decl;
  return key.dump();
}

}  // namespace

std::vector<Entry> StudioLibrary::note_lines(const json& doc, const Model* model,
                                             const PackRegistry& packs) {
  std::vector<Entry> saved;
  if (!enabled() || drafts_off_ || !doc.is_object() || !doc.contains("lines") ||
      !doc["lines"].is_object())
    return saved;
  const bool opening = !remembered_;
  remembered_ = true;
  try {
    for (const auto& [line, steps] : doc["lines"].items()) {
      if (!steps.is_array() || steps.empty()) continue;  // an entry's name, or nothing yet
      std::string key = line_key(doc, steps);
      auto [it, is_new] = line_keys_.try_emplace(line, key);
      if (opening || (!is_new && it->second == key)) continue;
      if (!model) {  // drafted once the model is valid again, if still changed
        if (is_new) line_keys_.erase(it);
        continue;
      }
      it->second = std::move(key);
      Entry e = library::make_entry(doc, *model, packs,
                                    {draft_name(line), line, "", "", model_file_, true});
      if (e.source_model.empty()) e.source_model = "(not saved yet)";
      // the newest draft may be this content already: a studio opened again, an undo
      if (const auto last = open().newest_draft(e.name); last && last->hash == e.hash) continue;
      open().save(e);
      saved.push_back(std::move(e));
    }
  } catch (const std::exception& e) {
    drafts_off_ = true;
    draft_failure_ = std::string("drafts are off for this session: ") + e.what();
  }
  return saved;
}

std::string StudioLibrary::take_draft_failure() {
  return std::exchange(draft_failure_, {});
}

std::vector<Entry> StudioLibrary::search(const std::string& text, bool with_drafts) {
  if (!fs::exists(file_) && enabled()) return {};  // nothing saved yet: no file made for a look
  return open().search(text, with_drafts);
}

Entry StudioLibrary::find(const std::string& name, std::optional<std::int64_t> version) {
  if (auto e = open().find(name, version)) return *e;
  std::string versions;
  for (const auto v : open().versions(name))
    versions += (versions.empty() ? "" : ", ") + std::to_string(v);
  throw library::LibraryError(
      "no entry " + (version ? library::entry_label(name, *version) : name) + " in " +
      file_.string() + (versions.empty() ? "" : " (its versions: " + versions + ")"));
}

Entry StudioLibrary::publish(const json& doc, const Model& model, const PackRegistry& packs,
                             const std::string& line, const std::string& name,
                             const std::string& doc_text) {
  Entry e = library::make_entry(doc, model, packs, {name, line, doc_text, "", model_file_});
  if (e.source_model.empty()) e.source_model = "(not saved yet)";
  open().save(e);
  return e;
}

json entry_row_json(const Entry& entry) {
  json row = library::entry_summary_json(entry);
  row["draft"] = entry.draft;
  json in = json::array(), out = json::array();
  if (entry.kind == "line" && entry.content.contains("ports")) {
    for (const auto& p : entry.content["ports"].value("in", json::array()))
      in.push_back(p.value("name", ""));
    for (const auto& p : entry.content["ports"].value("out", json::array()))
      out.push_back(p.value("name", ""));
  }
  row["ports"] = {{"in", in}, {"out", out}};
  return row;
}

std::string insert_report_text(const Entry& entry, const std::string& line,
                               const library::InsertReport& r) {
  std::string text =
      "inserted " + library::entry_label(entry.name, entry.version) + " into line " + line;
  const auto list = [&text](const char* what, const std::vector<std::string>& items) {
    if (items.empty()) return;
    text += std::string("; ") + what + " ";
    for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  };
  std::vector<std::string> renamed;
  for (const auto& [from, to] : r.renamed) renamed.push_back(from + " -> " + to);
  list("renamed", renamed);
  list("wired", r.wired);
  list("added pack", r.packs_added);
  list("left to wire (the model is not valid until they are)", r.left);
  return text;
}

}  // namespace morphomap::host::studio
