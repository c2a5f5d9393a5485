#pragma once
// The studio's side of the library (docs/design/0027-studio-library.md): the draft version saved
// whenever an edit changes a line, and what the library pane asks for: search, one entry to
// preview, insert into a line, publish a line, write out a line that names an entry.
//
// The library file is opened on first use and kept open (WAL mode: `morphomap library` commands
// use it meanwhile). A library that cannot be used turns drafts off for the session, with one
// warning; the pane's requests then get the library's message.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "library/entry.hpp"
#include "library/entry_insertion.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host::library {
class Library;
}

namespace morphomap::host::studio {

class StudioLibrary {
 public:
  /// `file` empty: no library (every request is refused, no drafts).
  StudioLibrary(std::filesystem::path file, std::filesystem::path model_file);
  ~StudioLibrary();
  StudioLibrary(const StudioLibrary&) = delete;
  StudioLibrary& operator=(const StudioLibrary&) = delete;

  bool enabled() const { return !file_.empty(); }
  const std::filesystem::path& file() const { return file_; }

  /// The model was saved as another file: its drafts are named after that one from now on.
  void set_model_file(std::filesystem::path file) { model_file_ = std::move(file); }

  /// What this model's drafts are named before the line: "FOLDER/STEM" ("untitled" unsaved).
  std::string draft_prefix() const;
  /// The draft entry name of a line of this model: draft_prefix() + "/" + line.
  std::string draft_name(const std::string& line) const { return draft_prefix() + "/" + line; }

  /// Takes the model's lines as they are: the first call only remembers them (opening a model
  /// is not an edit); each later one saves a draft version of every line that changed since
  /// (when `model`, the text loaded, is valid: a line changed in an invalid text is drafted once
  /// the text is valid again) and returns those drafts. Lines that name an entry are not drafted.
  std::vector<library::Entry> note_lines(const nlohmann::json& doc, const Model* model,
                                         const PackRegistry& packs);
  /// Why drafts stopped ("" while they work); said once, then drafts are off.
  std::string take_draft_failure();

  std::vector<library::Entry> search(const std::string& text, bool with_drafts);
  library::Entry find(const std::string& name, std::optional<std::int64_t> version);
  /// Saves `line` of the valid model `doc` as the next published version of `name`.
  library::Entry publish(const nlohmann::json& doc, const Model& model, const PackRegistry& packs,
                         const std::string& line, const std::string& name,
                         const std::string& doc_text);

 private:
  library::Library& open();

  std::filesystem::path file_, model_file_;
  std::unique_ptr<library::Library> library_;
  std::map<std::string, std::string> line_keys_;  // line -> line_key() last remembered
  bool remembered_ = false;
  bool drafts_off_ = false;
  std::string draft_failure_;
};

/// The `library_entries` row of an entry: its summary with its ports' names.
nlohmann::json entry_row_json(const library::Entry& entry);

/// The log line of an insert: what was renamed, wired, added and left to wire.
std::string insert_report_text(const library::Entry& entry, const std::string& line,
                               const library::InsertReport& report);

}  // namespace morphomap::host::studio
