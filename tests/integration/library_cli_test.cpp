// The library of process lines through the morphomap command (issue 17): a line saved, exported,
// imported elsewhere and inserted gives the same frames as the model it came from; a model that
// names an entry runs; concurrent saves lose nothing; a save killed in its transaction leaves
// every earlier version whole.
#include <signal.h>

#include <chrono>
#include <set>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "library/library_store.hpp"
#include "library_test_support.hpp"

namespace {

using namespace library_test;
using nlohmann::json;
using ::testing::HasSubstr;

const fs::path kFabric = fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "fabric_tearing";

/// The fabric example in `dir` (model and scene) with its modification line and the line's
/// components taken out; with `line_as`, that line is given as this string instead.
fs::path fabric_without_tearing(const fs::path& dir, const std::string& name,
                                const std::string& line_as = "") {
  fs::copy_file(kFabric / "scene.json", dir / "scene.json", fs::copy_options::skip_existing);
  json model = json::parse(read_text(kFabric / "model.json"));
  for (const char* c : {"sense", "select", "tear"}) model["components"].erase(c);
  model["lines"].erase("modification");
  if (!line_as.empty()) model["lines"]["modification"] = line_as;
  write_text(dir / name, model.dump(2));
  return dir / name;
}

/// Every frame file a run wrote (run.json, which records times and the model's path, aside).
std::map<std::string, std::string> frames_of(const fs::path& run) {
  std::map<std::string, std::string> out;
  for (const auto& f : fs::directory_iterator(run))
    if (f.path().extension() == ".obj") out[f.path().filename()] = read_text(f.path());
  return out;
}

void expect_same_frames(const fs::path& a, const fs::path& b) {
  const auto fa = frames_of(a), fb = frames_of(b);
  ASSERT_EQ(fa.size(), 48u);  // frames 0..47
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) EXPECT_TRUE(fb.at(name) == bytes) << name << " differs";
}

fs::path run_model(const fs::path& model, const fs::path& out, const std::string& library,
                   const fs::path& dir) {
  const auto r = run_morphomap(
      {"--library", library, "run", model.string(), "--out", out.string(), "--quiet"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

TEST(LibraryCli, ASavedLineExportedImportedAndInsertedRunsToTheSameBytes) {
  const auto dir = scratch("round_trip");
  const std::string a = (dir / "a.sqlite").string(), b = (dir / "b.sqlite").string();
  auto r = run_morphomap({"library", "--library", a, "save", (kFabric / "model.json").string(),
                          "--line", "modification", "--as", "fabric_tear"},
                         dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("saved fabric_tear@1"));
  r = run_morphomap(
      {"--library", a, "library", "export", "fabric_tear", "-o", (dir / "bundle.json").string()},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_morphomap({"--library", b, "library", "import", (dir / "bundle.json").string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path model = fabric_without_tearing(dir, "model.json");
  EXPECT_NE(run_morphomap({"validate", model.string()}, dir).exit_code, 0);  // regroup reads tear
  r = run_morphomap({"--library", b, "library", "insert", "fabric_tear", "--into", model.string(),
                     "--line", "modification"},
                    dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr("left to wire")));
  expect_same_frames(run_model(kFabric / "model.json", dir / "original", b, dir),
                     run_model(model, dir / "inserted", b, dir));
}

TEST(LibraryCli, AModelNamingAnEntryValidatesRunsAndRecordsTheEntry) {
  const auto dir = scratch("reference");
  const std::string lib = (dir / "lib.sqlite").string();
  ASSERT_EQ(run_morphomap({"--library", lib, "library", "save", (kFabric / "model.json").string(),
                           "--line", "modification", "--as", "fabric_tear"},
                          dir)
                .exit_code,
            0);
  const fs::path model = fabric_without_tearing(dir, "model.json", "fabric_tear@1");
  auto r = run_morphomap({"--library", lib, "validate", model.string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = run_model(model, dir / "out", lib, dir);
  expect_same_frames(run_model(kFabric / "model.json", dir / "original", lib, dir), out);
  const json run = json::parse(read_text(out / "run.json"));
  EXPECT_EQ(run["library"]["modification"]["entry"], "fabric_tear");
  EXPECT_EQ(run["library"]["modification"]["version"], 1);
  const json shown = json::parse(
      run_morphomap({"--library", lib, "library", "show", "fabric_tear@1", "--json"}, dir).out);
  EXPECT_EQ(run["library"]["modification"]["hash"], shown["hash"]);

  const fs::path missing = fabric_without_tearing(dir, "missing.json", "fabric_tear@7");
  r = run_morphomap({"--library", lib, "validate", missing.string()}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/lines/modification: no entry fabric_tear@7"));
  EXPECT_THAT(r.err, HasSubstr("its versions: 1"));
}

/// `count` saves of the fabric line by each of `writers` processes at once, each with its own doc.
void save_concurrently(const std::string& lib, int writers, int count, const fs::path& dir) {
  std::vector<pid_t> pids;
  for (int w = 0; w < writers; ++w) {
    const pid_t pid = ::fork();
    if (pid != 0) {
      pids.push_back(pid);
      continue;
    }
    int failures = 0;
    for (int i = 0; i < count; ++i)
      failures +=
          run_morphomap({"--library", lib, "library", "save", (kFabric / "model.json").string(),
                         "--line", "modification", "--as", "tear", "--doc",
                         "w" + std::to_string(w) + "-" + std::to_string(i)},
                        dir / ("w" + std::to_string(w)))
              .exit_code != 0;
    ::_exit(failures);
  }
  for (const pid_t pid : pids) EXPECT_EQ(wait_exit_code(pid), 0) << "a save failed";
}

TEST(LibraryCli, TwoProcessesSavingAtOnceLoseNothing) {
  const auto dir = scratch("concurrent");
  fs::create_directories(dir / "w0");
  fs::create_directories(dir / "w1");
  const std::string lib = (dir / "lib.sqlite").string();
  constexpr int kWriters = 2, kSaves = 8;
  save_concurrently(lib, kWriters, kSaves, dir);
  const json all =
      json::parse(run_morphomap({"--library", lib, "library", "list", "--json"}, dir).out);
  std::set<std::int64_t> versions;
  std::set<std::string> docs;
  for (const auto& e : all) {
    versions.insert(e["version"].get<std::int64_t>());
    docs.insert(e["doc"].get<std::string>());
  }
  EXPECT_EQ(all.size(), std::size_t{kWriters * kSaves});
  EXPECT_EQ(versions.size(), std::size_t{kWriters * kSaves});  // no version given twice
  EXPECT_EQ(*versions.rbegin(), kWriters * kSaves);            // and none skipped
  EXPECT_EQ(docs.size(), std::size_t{kWriters * kSaves});      // every save is there
}

TEST(LibraryCli, ASaveKilledInItsTransactionLeavesEveryEarlierVersion) {
  const auto dir = scratch("killed");
  const std::string lib = (dir / "lib.sqlite").string();
  const std::vector<std::string> save = {
      "--library", lib, "library", "save", (kFabric / "model.json").string(), "--as", "fabric"};
  for (int i = 0; i < 2; ++i) ASSERT_EQ(run_morphomap(save, dir).exit_code, 0);
  const fs::path stalled = dir / "stalled";
  const pid_t pid =
      spawn(save, dir / "killed", {"MORPHOMAP_LIBRARY_STALL_SAVE=" + stalled.string()});
  for (int i = 0; i < 600 && !fs::exists(stalled); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(stalled)) << "the save never reached its transaction";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  {
    morphomap::host::library::Library library(lib, false);
    EXPECT_EQ(library.integrity_check(), "ok");
    EXPECT_EQ(library.versions("fabric"), (std::vector<std::int64_t>{1, 2}));
    for (const std::int64_t v : {1, 2}) EXPECT_TRUE(library.find("fabric", v)->content.is_object());
  }
  const auto r = run_morphomap(save, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("saved fabric@3"));
}

}  // namespace

namespace {

TEST(LibraryCli, TheStarterBundleImportsAndMatchesTheExamplesLines) {
  const auto dir = scratch("starter");
  const std::string lib = (dir / "lib.sqlite").string();
  const fs::path starter =
      fs::path(MORPHOMAP_TEST_EXAMPLES_DIR) / "library" / "starter.bundle.json";
  auto r = run_morphomap({"--library", lib, "library", "import", starter.string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("imported 4, skipped 0"));
  // each entry is what its example's line saves to today (make_starter.sh writes it again)
  const std::string fresh = (dir / "fresh.sqlite").string();
  // kept in a variable: a range-for over ["entries"] of a temporary would read freed memory
  const json bundle = json::parse(read_text(starter));
  for (const auto& e : bundle["entries"]) {
    const fs::path model = fs::path(MORPHOMAP_TEST_EXAMPLES_DIR).parent_path() /
                           e["source"]["model"].get<std::string>();
    r = run_morphomap({"--library", fresh, "library", "save", model.string(), "--line",
                       e["source"]["line"].get<std::string>(), "--as", "now"},
                      dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("hash " + e["hash"].get<std::string>()))
        << e["name"] << " is out of date: run examples/library/make_starter.sh";
  }
}

}  // namespace

namespace {

TEST(LibraryCli, ListSearchesTypesAndDiffSaysWhatChangedWhere) {
  const auto dir = scratch("list_diff");
  const std::string lib = (dir / "lib.sqlite").string();
  json model = json::parse(read_text(kFabric / "model.json"));
  fs::copy_file(kFabric / "scene.json", dir / "scene.json");
  model["components"]["sense"]["params"]["threshold"] = 1.5;
  write_text(dir / "softer.json", model.dump(2));
  for (const fs::path& m : {kFabric / "model.json", dir / "softer.json"})
    ASSERT_EQ(run_morphomap({"--library", lib, "library", "save", m.string(), "--line",
                             "modification", "--as", "tear", "--doc", "cloth"},
                            dir)
                  .exit_code,
              0);
  ASSERT_EQ(run_morphomap({"--library", lib, "library", "save", (kFabric / "model.json").string(),
                           "--line", "animation", "--as", "follow"},
                          dir)
                .exit_code,
            0);
  auto r = run_morphomap({"--library", lib, "library", "list", "unsew"}, dir);
  EXPECT_THAT(r.out, HasSubstr("tear@2  line  (2 versions)  cloth"));
  EXPECT_THAT(r.out, Not(HasSubstr("follow")));
  r = run_morphomap({"--library", lib, "library", "diff", "tear@1", "tear@2"}, dir);
  EXPECT_THAT(r.out, HasSubstr("~ /content/components/sense/params/threshold: 1.25 -> 1.5"));
  EXPECT_THAT(r.out, HasSubstr("~ /hash: "));
  EXPECT_THAT(r.out, HasSubstr("~ /source/model: "));
  r = run_morphomap({"--library", lib, "library", "show", "tear@3"}, dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.err, HasSubstr("no entry tear@3 (its versions: 1, 2)"));
  r = run_morphomap({"--library", lib, "library", "show", "tear@x"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("expected ENTRY or ENTRY@VERSION"));
}

}  // namespace
