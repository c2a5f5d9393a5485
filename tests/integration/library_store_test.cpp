// The library's store, bundles and insertion through their API (issue 17): malformed bundles and
// foreign or damaged files get located messages, never a crash; an entry inserted where its
// names are taken is renamed and its ports wired by name; a model naming an entry whose pack is
// missing says which pack.
#include <sqlite3.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "library/entry_insertion.hpp"
#include "library/library_bundle.hpp"
#include "library/library_store.hpp"
#include "library/line_references.hpp"
#include "library_test_support.hpp"

namespace {

using namespace library_test;
using namespace morphomap::host::library;
using nlohmann::json;
using nlohmann::ordered_json;
using ::testing::HasSubstr;

/// A line entry of two components: `probe` reads grid.cells from outside, `cut` reads probe.
Entry two_step_line(const std::string& name = "cutter") {
  Entry e;
  e.name = name;
  e.version = 1;
  e.kind = "line";
  e.author = "test";
  e.created = "2026-01-01T00:00:00Z";
  e.packs = {{"core", "0.1.0"}};
  e.source_model = "/nowhere/model.json";
  e.content = json::parse(R"({
    "steps": ["probe", {"if": "probe.any", "then": ["cut"]}],
    "components": {
      "probe": {"type": "core.SharedCells", "inputs": {"pairs": "sense.pairs"}},
      "cut": {"type": "core.Unsew", "inputs": {"cells": "probe.cells"}}
    },
    "ports": {"in": [{"name": "sense.pairs", "type": "point_pairs",
                      "to": [{"component": "probe", "inlet": "pairs"}]}], "out": []}
  })");
  e.hash = content_hash(e.kind, e.content);
  return e;
}

std::string bundle_error(const fs::path& file) {
  try {
    read_bundle(file);
  } catch (const BundleError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string library_error(const fs::path& file) {
  try {
    Library library(file, true);
    library.search("");
  } catch (const LibraryError& e) {
    return e.what();
  }
  return "(opened)";
}

TEST(LibraryBundle, AMalformedBundleIsRefusedWithEachProblemAtItsPointer) {
  const auto dir = scratch("bundles");
  write_text(dir / "text.json", "{\"morphomap_library_bundle\": 1,\n \"entries\": [}");
  EXPECT_THAT(bundle_error(dir / "text.json"), HasSubstr("not valid JSON"));
  EXPECT_THAT(bundle_error(dir / "text.json"), HasSubstr("line 2"));
  write_text(dir / "model.json", R"({"morphomap": 1, "packs": []})");
  EXPECT_THAT(bundle_error(dir / "model.json"),
              HasSubstr("/morphomap_library_bundle: missing: this is not a MorphoMap library"));
  write_text(dir / "future.json", R"({"morphomap_library_bundle": 9, "entries": []})");
  EXPECT_THAT(bundle_error(dir / "future.json"), HasSubstr("bundle format 9"));

  json bundle = bundle_json({two_step_line(), two_step_line("other")});
  bundle["entries"][0]["content"]["components"]["cut"]["params"] = {{"alpha", 1}};  // tampered
  bundle["entries"][1].erase("author");
  bundle["entries"][1]["version"] = 0;
  write_text(dir / "bad.json", bundle.dump(2));
  const std::string why = bundle_error(dir / "bad.json");
  EXPECT_THAT(why, HasSubstr("3 problems"));
  EXPECT_THAT(why, HasSubstr("/entries/0/hash: " + two_step_line().hash +
                             " is not the hash of the content"));
  EXPECT_THAT(why, HasSubstr("/entries/1/author: missing"));
  EXPECT_THAT(why, HasSubstr("/entries/1/version: expected a version number >= 1, got 0"));

  write_text(dir / "twice.json", bundle_json({two_step_line(), two_step_line()}).dump());
  EXPECT_THAT(bundle_error(dir / "twice.json"),
              HasSubstr("/entries/1: cutter@1 is in the bundle twice"));
}

TEST(LibraryBundle, AnImportThatConflictsWritesNothingAndNamesBothHashes) {
  const auto dir = scratch("conflict");
  Library library(dir / "lib.sqlite", true);
  library.import({two_step_line()});
  Entry changed = two_step_line();
  changed.content["components"]["cut"]["params"] = {{"alpha", 1}};
  changed.hash = content_hash(changed.kind, changed.content);
  try {
    library.import({two_step_line("fresh"), changed});
    FAIL() << "a conflicting import was accepted";
  } catch (const LibraryError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cutter@1 is already in the library with another content"));
    EXPECT_THAT(e.what(), HasSubstr(two_step_line().hash));
    EXPECT_THAT(e.what(), HasSubstr(changed.hash));
  }
  EXPECT_TRUE(library.versions("fresh").empty());  // one transaction: nothing of it is there
  EXPECT_EQ(library.import({two_step_line()}).skipped, std::vector<std::string>{"cutter@1"});
}

TEST(LibraryStore, AFileThatIsNotALibraryIsRefusedSayingWhatItIs) {
  const auto dir = scratch("foreign");
  write_text(dir / "notes.sqlite", std::string(4096, 'x'));
  EXPECT_THAT(library_error(dir / "notes.sqlite"), HasSubstr("not an SQLite database"));

  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "other.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE songs (title TEXT)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THAT(library_error(dir / "other.sqlite"),
              HasSubstr("an SQLite database of another program (tables songs)"));

  { Library made(dir / "future.sqlite", true); }
  ASSERT_EQ(sqlite3_open((dir / "future.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THAT(library_error(dir / "future.sqlite"), HasSubstr("schema version 99 is newer"));

  EXPECT_THAT(library_error(dir / "missing" / "deep.sqlite"), HasSubstr("(opened)"));  // made
  try {
    Library absent(dir / "absent.sqlite", false);
    FAIL() << "a missing library was opened";
  } catch (const LibraryError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no library here yet"));
  }
}

TEST(LibraryStore, ASchemaOneLibraryIsMigratedKeepingItsEntriesAsPublished) {
  const auto dir = scratch("migrate");
  const fs::path file = dir / "old.sqlite";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  const Entry old = two_step_line();
  // schema version 1 as the first MorphoMap with a library wrote it
  const std::string v1 =
      "CREATE TABLE entries (name TEXT NOT NULL, version INTEGER NOT NULL CHECK (version >= 1),"
      " kind TEXT NOT NULL CHECK (kind IN ('line', 'model')), doc TEXT NOT NULL,"
      " author TEXT NOT NULL, created TEXT NOT NULL, packs TEXT NOT NULL, content TEXT NOT NULL,"
      " hash TEXT NOT NULL, source_model TEXT NOT NULL, source_line TEXT NOT NULL,"
      " types TEXT NOT NULL, PRIMARY KEY (name, version));"
      "INSERT INTO entries VALUES ('cutter', 1, 'line', '', 'test', '2026-01-01T00:00:00Z', '" +
      old.packs.dump() + "', '" + old.content.dump() + "', '" + old.hash +
      "', '/nowhere/model.json', '', 'core.SharedCells core.Unsew');"
      "PRAGMA user_version = 1; PRAGMA application_id = 1296911426;";
  ASSERT_EQ(sqlite3_exec(db, v1.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  Library library(file, false);
  const auto listed = library.search("");
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_FALSE(listed[0].draft);
  EXPECT_EQ(listed[0].hash, old.hash);
  Entry draft = two_step_line();
  draft.draft = true;
  draft.content["components"]["cut"]["params"] = {{"alpha", 1}};
  EXPECT_EQ(library.save(draft), 2);
  EXPECT_EQ(library.search("").size(), 1u);  // drafts only when asked
  EXPECT_EQ(library.search("", true).size(), 2u);
  EXPECT_EQ(library.find("cutter", std::nullopt)->version, 1);  // the newest published one
  EXPECT_EQ(library.newest_draft("cutter")->version, 2);
  EXPECT_EQ(library.integrity_check(), "ok");
}

TEST(LibraryStore, ADamagedLibraryIsAMessageNotACrash) {
  const auto dir = scratch("damaged");
  const fs::path file = dir / "lib.sqlite";
  {
    Library library(file, true);
    for (int i = 0; i < 40; ++i) {  // pages enough that the damage lands in the table
      Entry e = two_step_line();
      e.doc = std::string(2000, 'd');
      library.save(e);
    }
    library.integrity_check();
  }
  std::string bytes = read_text(file);
  ASSERT_GT(bytes.size(), 16384u);
  for (std::size_t i = 4096; i < bytes.size(); i += 7) bytes[i] = static_cast<char>(i * 31);
  write_text(file, bytes);
  fs::remove(file.string() + "-wal");
  fs::remove(file.string() + "-shm");
  const std::string why = library_error(file);
  EXPECT_THAT(why, HasSubstr(file.string()));
  EXPECT_THAT(why, ::testing::AnyOf(HasSubstr("damaged"), HasSubstr("not an SQLite database")));
}

TEST(LibraryInsert, TakenNamesAreRenamedWithThePrefixAndPortsWiredByName) {
  ordered_json model = ordered_json::parse(R"({
    "morphomap": 1, "packs": ["physics"],
    "components": {"sense": {"type": "core.PairDistance"}, "probe": {"type": "core.SharedCells"}},
    "lines": {"modification": ["sense", "probe"]}
  })");
  EXPECT_THROW(insert_entry(model, two_step_line(), {"modification", "", {}}), InsertError);
  const InsertReport r = insert_entry(model, two_step_line(), {"modification", "c_", {}});
  EXPECT_EQ(r.renamed, (std::map<std::string, std::string>{{"probe", "c_probe"}}));
  EXPECT_EQ(r.wired, std::vector<std::string>{"sense.pairs -> sense.pairs"});
  EXPECT_TRUE(r.left.empty());
  EXPECT_EQ(model["components"]["c_probe"]["inputs"]["pairs"], "sense.pairs");
  EXPECT_EQ(model["components"]["cut"]["inputs"]["cells"], "c_probe.cells");
  EXPECT_EQ(model["lines"]["modification"].dump(),
            R"(["sense","probe","c_probe",{"if":"c_probe.any","then":["cut"]}])");
  EXPECT_EQ(model["packs"].dump(), R"(["physics","core"])");
}

TEST(LibraryInsert, APortWithNothingOfItsNameIsReportedOrWiredAsAsked) {
  const auto fresh = [] {
    return ordered_json::parse(R"({"morphomap": 1, "packs": [], "components": {}, "lines": {}})");
  };
  ordered_json model = fresh();
  InsertReport r = insert_entry(model, two_step_line(), {"frame_updaters", "", {}});
  ASSERT_EQ(r.left.size(), 1u);
  EXPECT_THAT(r.left[0], HasSubstr("sense.pairs (point_pairs), read by probe.pairs"));
  model = fresh();
  r = insert_entry(model, two_step_line(), {"frame_updaters", "", {{"sense.pairs", "s.pairs"}}});
  EXPECT_TRUE(r.left.empty());
  EXPECT_EQ(model["components"]["probe"]["inputs"]["pairs"], "s.pairs");
}

TEST(LibraryReferences, AnEntryWhosePackIsMissingIsReportedByPackName) {
  const auto dir = scratch("missing_pack");
  Entry e = two_step_line();
  e.packs = {{"core", "0.1.0"}, {"weather", "2.0.0"}};
  Library(dir / "lib.sqlite", true).import({e});
  morphomap::host::PackRegistry packs;
  packs.add_directory(MORPHOMAP_TEST_PACK_DIR);
  const std::string model = R"({"morphomap": 1, "packs": ["core"],
    "components": {"sense": {"type": "core.PairDistance"}},
    "lines": {"modification": "cutter@1", "export": "cutter"}})";
  const auto out = resolve_line_references(model, packs, dir / "lib.sqlite");
  std::map<std::string, std::string> by_line;
  for (const auto& p : out.problems) by_line[p.pointer] = p.message;
  ASSERT_EQ(by_line.size(), 2u);
  EXPECT_THAT(by_line["/lines/export"], HasSubstr("\"ENTRY@VERSION\""));
  EXPECT_THAT(by_line["/lines/modification"], HasSubstr("cutter@1 needs pack 'weather' 2.0.0"));
}

}  // namespace
