#include "library/library_store.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace morphomap::host::library {

namespace fs = std::filesystem;

namespace {

/// "MMLB": what PRAGMA application_id says in a MorphoMap library, so a foreign SQLite file is
/// told apart from an empty one.
constexpr std::int64_t kApplicationId = 0x4D4D4C42;
constexpr int kBusyMs = 30000;  // a save waits this long for another process's transaction

/// kMigrations[v] takes a library of schema version v to v + 1; version 0 is an empty file.
const std::vector<std::string> kMigrations = {
    "CREATE TABLE entries ("
    " name TEXT NOT NULL, version INTEGER NOT NULL CHECK (version >= 1),"
    " kind TEXT NOT NULL CHECK (kind IN ('line', 'model')),"
    " doc TEXT NOT NULL, author TEXT NOT NULL, created TEXT NOT NULL,"
    " packs TEXT NOT NULL, content TEXT NOT NULL, hash TEXT NOT NULL,"
    " source_model TEXT NOT NULL, source_line TEXT NOT NULL, types TEXT NOT NULL,"
    " PRIMARY KEY (name, version))",
    // 1 -> 2: the studio's draft versions, saved as the user edits a line (kept apart from the
    // published ones: list, show and insert by name take the newest published version)
    "ALTER TABLE entries ADD COLUMN draft INTEGER NOT NULL DEFAULT 0",
};

constexpr const char* kColumns =
    "name, version, kind, doc, author, created, packs, content, hash, source_model, source_line, "
    "draft";

/// A test hook: a save that finds this variable creates the file it names and waits there,
/// inside its transaction, to be killed (the test that a killed save loses nothing).
void stall_if_asked() {
  const char* file = std::getenv("MORPHOMAP_LIBRARY_STALL_SAVE");
  if (!file || !*file) return;
  std::ofstream(file) << ::getpid() << "\n";
  for (;;) ::pause();
}

}  // namespace

fs::path default_library_file() {
  if (const char* env = std::getenv("MORPHOMAP_LIBRARY"); env && *env) return env;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
    return fs::path(xdg) / "morphomap" / "library.sqlite";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : ".") / ".local" / "share" / "morphomap" / "library.sqlite";
}

Library::Library(const fs::path& file, bool create) {
  if (!fs::exists(file)) {
    if (!create)
      throw LibraryError(file.string() +
                         ": no library here yet (`morphomap library save` or `library import` "
                         "makes one; --library FILE or MORPHOMAP_LIBRARY names another)");
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
  }
  db_ = std::make_unique<Database>(file, create, kBusyMs);
  check_identity();
  migrate();
}

void Library::check_identity() {
  const std::int64_t id = db_->integer("PRAGMA application_id");  // not SQLite: fails here
  if (id == kApplicationId) return;
  if (id != 0)
    throw LibraryError(db_->file().string() + ": an SQLite database of another program " +
                       "(application_id " + std::to_string(id) + "), not a MorphoMap library");
  Statement tables(*db_, "SELECT name FROM sqlite_master WHERE type = 'table' LIMIT 3");
  std::string names;
  while (tables.step()) names += (names.empty() ? "" : ", ") + tables.text(0);
  if (!names.empty())
    throw LibraryError(db_->file().string() + ": an SQLite database of another program (tables " +
                       names + "), not a MorphoMap library");
}

void Library::migrate() {
  if (db_->integer("PRAGMA user_version") >= kLibrarySchemaVersion &&
      db_->integer("PRAGMA application_id") == kApplicationId) {
    if (db_->integer("PRAGMA user_version") > kLibrarySchemaVersion)
      throw LibraryError(db_->file().string() + ": library schema version " +
                         std::to_string(db_->integer("PRAGMA user_version")) +
                         " is newer than this MorphoMap reads (" +
                         std::to_string(kLibrarySchemaVersion) + "): use a newer MorphoMap");
    return;
  }
  db_->integer("PRAGMA journal_mode = WAL");  // persistent; readers never block a writer
  Transaction t(*db_);
  // read again inside the lock: another process may have made the schema meanwhile
  for (auto v = db_->integer("PRAGMA user_version"); v < kLibrarySchemaVersion; ++v)
    db_->exec(kMigrations[static_cast<std::size_t>(v)]);
  db_->exec("PRAGMA user_version = " + std::to_string(kLibrarySchemaVersion));
  db_->exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  t.commit();
}

void Library::insert(const Entry& e) {
  Statement s(*db_, std::string("INSERT INTO entries (") + kColumns +
                        ", types) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  s.bind(1, e.name).bind(2, e.version).bind(3, e.kind).bind(4, e.doc).bind(5, e.author);
  s.bind(6, e.created).bind(7, e.packs.dump()).bind(8, e.content.dump()).bind(9, e.hash);
  s.bind(10, e.source_model).bind(11, e.source_line).bind(12, std::int64_t{e.draft ? 1 : 0});
  s.bind(13, component_types(e));
  s.step();
}

std::int64_t Library::next_version(const std::string& name) {
  Statement next(*db_, "SELECT coalesce(max(version), 0) + 1 FROM entries WHERE name = ?");
  next.bind(1, name).step();
  return next.integer(0);
}

std::int64_t Library::save(Entry& entry) {
  Transaction t(*db_);
  entry.version = next_version(entry.name);
  entry.hash = content_hash(entry.kind, entry.content);
  insert(entry);
  stall_if_asked();
  t.commit();
  return entry.version;
}

std::vector<Entry> Library::rows(const std::string& where, const std::vector<std::string>& args) {
  Statement s(*db_, std::string("SELECT ") + kColumns + " FROM entries " + where);
  for (std::size_t i = 0; i < args.size(); ++i) s.bind(static_cast<int>(i + 1), args[i]);
  std::vector<Entry> out;
  while (s.step()) {
    Entry e;
    e.name = s.text(0);
    e.version = s.integer(1);
    e.kind = s.text(2);
    e.doc = s.text(3);
    e.author = s.text(4);
    e.created = s.text(5);
    const auto packs = nlohmann::json::parse(s.text(6), nullptr, false);
    e.content = nlohmann::json::parse(s.text(7), nullptr, false);
    if (packs.is_discarded() || e.content.is_discarded())
      throw LibraryError(db_->file().string() + ": entry " + entry_label(e.name, e.version) +
                         " is damaged (its packs or content are not JSON)");
    e.packs = packs;
    e.hash = s.text(8);
    e.source_model = s.text(9);
    e.source_line = s.text(10);
    e.draft = s.integer(11) != 0;
    out.push_back(std::move(e));
  }
  return out;
}

std::optional<Entry> Library::find(const std::string& name, std::optional<std::int64_t> version) {
  auto found = version ? rows("WHERE name = ? AND version = ?", {name, std::to_string(*version)})
                       : rows("WHERE name = ? ORDER BY draft, version DESC LIMIT 1", {name});
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

Entry Library::require(const std::string& name, std::optional<std::int64_t> version) {
  if (auto entry = find(name, version)) return *entry;
  std::string listed;
  for (const auto v : versions(name)) listed += (listed.empty() ? "" : ", ") + std::to_string(v);
  throw LibraryError(file().string() + ": no entry " +
                     (version ? entry_label(name, *version) : name) +
                     (listed.empty() ? "" : " (its versions: " + listed + ")"));
}

std::vector<std::int64_t> Library::versions(const std::string& name) {
  Statement s(*db_, "SELECT version FROM entries WHERE name = ? ORDER BY version");
  s.bind(1, name);
  std::vector<std::int64_t> out;
  while (s.step()) out.push_back(s.integer(0));
  return out;
}

std::vector<Entry> Library::search(const std::string& text, bool with_drafts) {
  return rows(
      "WHERE (instr(lower(name), lower(?1)) OR instr(lower(doc), lower(?1)) OR "
      "instr(lower(types), lower(?1)) OR ?1 = '') AND (draft = 0 OR ?2 = '1') "
      "ORDER BY name, version",
      {text, with_drafts ? "1" : "0"});
}

std::optional<Entry> Library::newest_draft(const std::string& name) {
  auto found = rows("WHERE name = ? AND draft = 1 ORDER BY version DESC LIMIT 1", {name});
  if (found.empty()) return std::nullopt;
  return std::move(found.front());
}

ImportResult Library::import(const std::vector<Entry>& entries) {
  ImportResult result;
  Transaction t(*db_);
  for (const auto& e : entries) {
    const auto there = find(e.name, e.version);
    if (!there) {
      insert(e);
      result.added.push_back(entry_label(e.name, e.version));
    } else if (there->hash == e.hash) {
      result.skipped.push_back(entry_label(e.name, e.version));
    } else {
      throw LibraryError(db_->file().string() + ": " + entry_label(e.name, e.version) +
                         " is already in the library with another content (hash " + there->hash +
                         " here, " + e.hash + " in the bundle); nothing was imported");
    }
  }
  t.commit();
  return result;
}

std::string Library::integrity_check() {
  Statement s(*db_, "PRAGMA integrity_check");
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
  return out;
}

}  // namespace morphomap::host::library
