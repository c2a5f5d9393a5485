// The library pane's messages (docs/design/0027-studio-library.md): search, preview, insert,
// publish and write out entries, and the drafts every edit of a line saves.
#include "library/entry_insertion.hpp"
#include "library/line_references.hpp"
#include "studio/studio_protocol.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

std::optional<std::int64_t> version_of(const json& m) {
  if (!m.contains("version")) return std::nullopt;
  return m["version"].get<std::int64_t>();
}

json saved_json(const library::Entry& e) {
  return {{"name", e.name}, {"version", e.version}, {"hash", e.hash}, {"draft", e.draft}};
}

/// The model text as a document that keeps its key order (the user's file), or why not.
ordered_json editable_doc(const std::string& text) {
  ordered_json doc = ordered_json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw std::invalid_argument("the model text is not a JSON object; fix it in the editor first");
  return doc;
}

}  // namespace

void StudioSession::save_drafts() {
  const json doc = json::parse(text_, nullptr, false);
  if (doc.is_discarded()) return;
  const std::vector<library::Entry> saved = library_.note_lines(doc, model_.get(), packs_);
  if (const std::string why = library_.take_draft_failure(); !why.empty()) log("warning", why);
  if (saved.empty()) return;
  json entries = json::array();
  for (const auto& e : saved) entries.push_back(saved_json(e));
  broadcast({{"type", "library_saved"}, {"entries", entries}});
}

void StudioSession::on_library_list(StudioOutput& from, const json& m) {
  json entries = json::array();
  for (const auto& e : library_.search(m.value("text", ""), m.value("drafts", false)))
    entries.push_back(entry_row_json(e));
  json answer{{"type", "library_entries"},
              {"library", library_.file().string()},
              {"entries", std::move(entries)}};
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  reply(from, request_id(m));
}

void StudioSession::on_library_show(StudioOutput& from, const json& m) {
  const library::Entry e = library_.find(m["name"].get<std::string>(), version_of(m));
  json answer{{"type", "library_entry"}, {"entry", library::entry_json(e)}};
  if (!request_id(m).is_null()) answer["id"] = request_id(m);
  send(from, answer);
  reply(from, request_id(m));
}

void StudioSession::on_library_insert(StudioOutput& from, const json& m) {
  const library::Entry e = library_.find(m["name"].get<std::string>(), version_of(m));
  ordered_json doc = editable_doc(text_);
  const std::string line = m["line"].get<std::string>();
  const library::InsertReport report =
      library::insert_entry(doc, e, {line, m.value("prefix", ""), {}});
  set_text(doc.dump(2) + "\n", &from, true, request_id(m));
  log(report.left.empty() ? "info" : "warning", insert_report_text(e, line, report));
  reply(from, request_id(m));
}

void StudioSession::on_library_publish(StudioOutput& from, const json& m) {
  if (!model_)
    throw std::invalid_argument(
        "the model has problems (see the model message): only a valid model's line is published");
  const json doc = json::parse(text_);
  const library::Entry e = library_.publish(doc, *model_, packs_, m["line"].get<std::string>(),
                                            m["name"].get<std::string>(), m.value("doc", ""));
  broadcast({{"type", "library_saved"}, {"entries", json::array({saved_json(e)})}});
  log("info", "published line " + e.source_line + " as " + library::entry_label(e.name, e.version) +
                  " (hash " + e.hash + ") in " + library_.file().string());
  reply(from, request_id(m));
}

void StudioSession::on_library_write_out(StudioOutput& from, const json& m) {
  ordered_json doc = editable_doc(text_);
  const std::string line = m["line"].get<std::string>();
  const LibraryLine was = library::write_out_line(doc, line, packs_, library_.file());
  set_text(doc.dump(2) + "\n", &from, true, request_id(m));
  log("info", "line " + line + " was " + library::entry_label(was.entry, was.version) +
                  "; written out into the model, so its components can be changed");
  reply(from, request_id(m));
}

bool StudioSession::write_out_line_of(nlohmann::ordered_json& doc, const std::string& instance) {
  const auto lines = doc.find("lines");
  if (lines == doc.end() || !lines->is_object() || !library_.enabled()) return false;
  for (const auto& [line, steps] : lines->items()) {
    if (!steps.is_string()) continue;
    ordered_json trial = doc;
    try {
      const LibraryLine was = library::write_out_line(trial, line, packs_, library_.file());
      if (!trial.contains("components") || !trial["components"].contains(instance)) continue;
      log("info", "line " + line + " was " + library::entry_label(was.entry, was.version) +
                      "; written out into the model so that " + instance + " can change");
      doc = std::move(trial);  // `line` names a key of the old document: not used after this
      return true;
    } catch (const std::exception&) {  // that line cannot be written out: not the one
    }
  }
  return false;
}

}  // namespace morphomap::host::studio
