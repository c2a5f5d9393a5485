#pragma once
// The library: one SQLite file of entries (library/entry.hpp), every version kept. WAL mode, so
// the studio and command-line calls share one file; every save and every import is one
// transaction, so a killed process leaves every earlier version whole; a schema version with
// migrations; a file that is not a MorphoMap library is refused with a message that says what it
// is (docs/design/0023-library.md).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "library/entry.hpp"
#include "library/sqlite_db.hpp"

namespace morphomap::host::library {

/// The library schema version this host writes; older files are migrated when opened.
inline constexpr std::int64_t kLibrarySchemaVersion = 2;

/// MORPHOMAP_LIBRARY, else $XDG_DATA_HOME/morphomap/library.sqlite, else
/// ~/.local/share/morphomap/library.sqlite.
std::filesystem::path default_library_file();

struct ImportResult {
  std::vector<std::string> added, skipped;  // "name@version"
};

class Library {
 public:
  /// Opens the library; `create` makes the file (and its folder) when it is not there, otherwise
  /// a missing file is a LibraryError that says how to make one.
  Library(const std::filesystem::path& file, bool create);

  /// Adds `entry` as the next version of its name (one more than the last); sets and returns it.
  std::int64_t save(Entry& entry);
  /// One version, or, when `version` is empty, the newest published one (the newest draft when
  /// the name has only drafts).
  std::optional<Entry> find(const std::string& name, std::optional<std::int64_t> version);
  /// find(), or a LibraryError naming the file, the entry and the versions it has.
  Entry require(const std::string& name, std::optional<std::int64_t> version);
  std::vector<std::int64_t> versions(const std::string& name);
  /// Every version whose name, doc or component types contain `text` (all when it is empty),
  /// by name then version; drafts only `with_drafts`.
  std::vector<Entry> search(const std::string& text, bool with_drafts = false);
  /// The newest draft version of `name`, if it has one.
  std::optional<Entry> newest_draft(const std::string& name);
  /// Adds entries with their own versions in one transaction. One already there with the same
  /// hash is skipped; one with another hash refuses the whole import (LibraryError, both hashes).
  ImportResult import(const std::vector<Entry>& entries);
  /// SQLite's integrity check: "ok" or what is wrong.
  std::string integrity_check();
  const std::filesystem::path& file() const { return db_->file(); }

 private:
  void check_identity();
  void migrate();
  void insert(const Entry& entry);
  std::int64_t next_version(const std::string& name);
  std::vector<Entry> rows(const std::string& where, const std::vector<std::string>& args);

  std::unique_ptr<Database> db_;
};

}  // namespace morphomap::host::library
