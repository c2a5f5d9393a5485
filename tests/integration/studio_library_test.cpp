// The studio's library pane and drafts through the session's messages (issue 17): an edit that
// changes a line saves one draft of that line and of no other; publishing, listing, previewing,
// inserting and writing out entries go through the same code as `morphomap library`; a studio
// without a library, or with a damaged one, says so and goes on editing. Every server message is
// checked against the protocol's schema (RecordingPage).

#include <gmock/gmock.h>

#include "library/library_store.hpp"
#include "library/line_references.hpp"
#include "studio_test_support.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::RecordingPage;
using ::testing::HasSubstr;

class StudioLibraryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fabric_copy(std::string("library_") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    library_file_ = dir_ / "lib" / "library.sqlite";
    const fs::path file = library_file_;
    library::install_line_resolver([file] { return file; });  // as `morphomap` does
  }
  void TearDown() override {
    if (session_) session_->detach(page_);
    session_.reset();
    fs::remove_all(dir_);
  }

  void open(const fs::path& model, fs::path library_file) {
    if (session_) session_->detach(page_);
    StudioOptions options{model, dir_ / "out"};
    options.library_file = std::move(library_file);
    session_ = std::make_unique<StudioSession>(test::studio_packs(), options);
    session_->attach(page_);
  }
  void open() { open(dir_ / "model.json", library_file_); }
  void send(const json& m) { session_->handle(page_, m.dump()); }
  void set_threshold(double value) {
    send({{"type", "set_param"}, {"instance", "sense"}, {"param", "threshold"}, {"value", value}});
  }
  std::vector<library::Entry> every_version(bool with_drafts) {
    return library::Library(library_file_, false).search("", with_drafts);
  }
  json text_doc() const { return json::parse(session_->session_json()["text"].get<std::string>()); }
  std::string errors() const {
    std::string out;
    for (const auto& e : page_.of_type("error")) out += e["message"].get<std::string>() + "\n";
    return out;
  }

  fs::path dir_, library_file_;
  RecordingPage page_;
  std::unique_ptr<StudioSession> session_;
};

TEST_F(StudioLibraryTest, OpeningAModelSavesNoDraftAndAnEditDraftsOnlyTheLineItChanged) {
  open();
  EXPECT_EQ(page_.messages[0]["library"], library_file_.string());
  EXPECT_EQ(page_.messages[0]["draft_prefix"], dir_.filename().string() + "/model");
  EXPECT_FALSE(fs::exists(library_file_));  // opening is not an edit: nothing written

  set_threshold(1.4);
  ASSERT_EQ(errors(), "");
  auto drafts = every_version(true);
  ASSERT_EQ(drafts.size(), 1u);
  const std::string name = dir_.filename().string() + "/model/modification";
  EXPECT_EQ(drafts[0].name, name);
  EXPECT_TRUE(drafts[0].draft);
  EXPECT_EQ(drafts[0].source_line, "modification");
  EXPECT_EQ(drafts[0].content["components"]["sense"]["params"]["threshold"], 1.4);
  EXPECT_TRUE(every_version(false).empty());  // drafts are not listed by default
  const json saved = page_.last("library_saved");
  ASSERT_FALSE(saved.is_null());
  EXPECT_EQ(saved["entries"][0]["name"], name);
  EXPECT_EQ(saved["entries"][0]["draft"], true);

  set_threshold(1.4);  // the same content again: no new version
  EXPECT_EQ(every_version(true).size(), 1u);
  // a studio opened again does not save what the newest draft already holds
  open();
  set_threshold(1.4);
  EXPECT_EQ(every_version(true).size(), 1u);
  set_threshold(1.25);  // back to the file's value: a draft of that content
  drafts = every_version(true);
  ASSERT_EQ(drafts.size(), 2u);
  EXPECT_EQ(drafts[1].version, 2);
  EXPECT_EQ(drafts[1].content["components"]["sense"]["params"]["threshold"], 1.25);
  // a published version is what `find` without a version gives, drafts or not
  send({{"type", "library_publish"}, {"line", "modification"}, {"name", name}});
  EXPECT_EQ(library::Library(library_file_, false).find(name, std::nullopt)->version, 3);
  set_threshold(1.6);
  EXPECT_EQ(library::Library(library_file_, false).find(name, std::nullopt)->version, 3);
  EXPECT_EQ(library::Library(library_file_, false).newest_draft(name)->version, 4);
}

TEST_F(StudioLibraryTest, APublishedLineIsListedPreviewedAndInsertedIntoAModelWithoutIt) {
  open();
  send({{"type", "library_publish"},
        {"id", 1},
        {"line", "modification"},
        {"name", "tear_line"},
        {"doc", "sense, select, unsew"}});
  ASSERT_EQ(errors(), "");
  const json saved = page_.last("library_saved");
  ASSERT_FALSE(saved.is_null());
  EXPECT_EQ(saved["entries"][0], (json{{"name", "tear_line"},
                                       {"version", 1},
                                       {"hash", saved["entries"][0]["hash"]},
                                       {"draft", false}}));

  send({{"type", "library_list"}, {"id", 2}, {"text", "unsew"}});
  const json list = page_.last("library_entries");
  ASSERT_EQ(list["entries"].size(), 1u);
  EXPECT_EQ(list["entries"][0]["name"], "tear_line");
  EXPECT_THAT(list["entries"][0]["types"].get<std::string>(), HasSubstr("core.Unsew"));
  EXPECT_EQ(list["entries"][0]["ports"]["out"], json::array({"tear.created"}));
  send({{"type", "library_list"}, {"text", "no such thing"}});
  EXPECT_TRUE(page_.last("library_entries")["entries"].empty());

  send({{"type", "library_show"}, {"id", 3}, {"name", "tear_line"}});
  const json shown = page_.last("library_entry")["entry"];
  EXPECT_EQ(shown["content"]["steps"], json::array({"sense", "select", "tear"}));
  EXPECT_EQ(shown["doc"], "sense, select, unsew");

  // the model without its tearing line, then the entry inserted where it was
  json doc = text_doc();
  for (const char* c : {"sense", "select", "tear"}) doc["components"].erase(c);
  doc["lines"]["modification"] = json::array();
  send({{"type", "edit"}, {"text", doc.dump(2)}});
  EXPECT_FALSE(page_.last("model")["valid"].get<bool>());  // regroup reads tear.created
  const json original = json::parse(test::file_text(dir_ / "model.json"));
  send({{"type", "library_insert"}, {"id", 4}, {"name", "tear_line"}, {"line", "modification"}});
  ASSERT_EQ(errors(), "");
  const json after = text_doc();
  EXPECT_EQ(after["lines"]["modification"], original["lines"]["modification"]);
  for (const char* c : {"sense", "select", "tear"})
    EXPECT_EQ(after["components"][c], original["components"][c]) << c;
  EXPECT_TRUE(page_.last("model")["valid"].get<bool>()) << page_.last("model")["problems"].dump();
  EXPECT_THAT(page_.last("log")["message"].get<std::string>(),
              HasSubstr("inserted tear_line@1 into line modification"));
  // the line went through an invalid text back to what it was when opened: nothing to draft
  for (const auto& e : every_version(true)) EXPECT_FALSE(e.draft) << e.name;

  // inserted again, the names are taken: refused without a prefix, renamed with one
  page_.clear();
  send({{"type", "library_insert"}, {"id", 5}, {"name", "tear_line"}, {"line", "modification"}});
  EXPECT_THAT(errors(), HasSubstr("the model already has a component"));
  send({{"type", "library_insert"},
        {"id", 6},
        {"name", "tear_line"},
        {"line", "modification"},
        {"prefix", "second_"}});
  EXPECT_TRUE(text_doc()["components"].contains("second_tear"));
}

TEST_F(StudioLibraryTest, AModelOpenedInvalidDraftsTheLineItGainsOnceValid) {
  open();
  send({{"type", "library_publish"}, {"line", "modification"}, {"name", "tear_line"}});
  json doc = text_doc();
  for (const char* c : {"sense", "select", "tear"}) doc["components"].erase(c);
  doc["lines"]["modification"] = json::array();
  std::ofstream(dir_ / "model.json") << doc.dump(2);
  open();
  EXPECT_FALSE(page_.last("model")["valid"].get<bool>());
  send({{"type", "library_insert"}, {"name", "tear_line"}, {"line", "modification"}});
  ASSERT_EQ(errors(), "");
  std::vector<std::string> drafts;
  for (const auto& e : every_version(true))
    if (e.draft) drafts.push_back(e.name + "@" + std::to_string(e.version));
  EXPECT_EQ(drafts, std::vector<std::string>{dir_.filename().string() + "/model/modification@1"});
}

TEST_F(StudioLibraryTest, ALineNamingAnEntryIsWrittenOutOnRequestOrWhenAParameterChanges) {
  open();
  send({{"type", "library_publish"}, {"line", "modification"}, {"name", "tear_line"}});
  json doc = text_doc();
  for (const char* c : {"sense", "select", "tear"}) doc["components"].erase(c);
  doc["lines"]["modification"] = "tear_line@1";
  send({{"type", "edit"}, {"text", doc.dump(2)}});
  ASSERT_EQ(errors(), "");
  ASSERT_TRUE(page_.last("model")["valid"].get<bool>()) << page_.last("model").dump();

  // level 1 on a component of the entry: the line is written out, then the parameter set
  set_threshold(1.5);
  ASSERT_EQ(errors(), "");
  json now = text_doc();
  EXPECT_EQ(now["lines"]["modification"], json::array({"sense", "select", "tear"}));
  EXPECT_EQ(now["components"]["sense"]["params"]["threshold"], 1.5);

  // level 2: written out on request
  send({{"type", "edit"}, {"text", doc.dump(2)}});
  send({{"type", "library_write_out"}, {"id", 7}, {"line", "modification"}});
  ASSERT_EQ(errors(), "");
  now = text_doc();
  EXPECT_EQ(now["lines"]["modification"], json::array({"sense", "select", "tear"}));
  EXPECT_EQ(now["components"]["sense"]["params"]["threshold"], 1.25);
  send({{"type", "library_write_out"}, {"id", 8}, {"line", "modification"}});
  EXPECT_THAT(errors(), HasSubstr("does not name a library entry"));
}

TEST_F(StudioLibraryTest, WithoutALibraryThePaneIsRefusedAndEditsGoOn) {
  open(dir_ / "model.json", fs::path());
  EXPECT_FALSE(page_.messages[0].contains("library"));
  send({{"type", "library_list"}, {"id", 1}});
  EXPECT_THAT(errors(), HasSubstr("no library"));
  set_threshold(1.4);
  EXPECT_TRUE(page_.last("model")["valid"].get<bool>());
  EXPECT_FALSE(fs::exists(library_file_));
}

TEST_F(StudioLibraryTest, ADamagedLibraryTurnsDraftsOffWithOneWarningAndEditsGoOn) {
  fs::create_directories(library_file_.parent_path());
  std::ofstream(library_file_) << std::string(4096, 'x');  // not SQLite
  open();
  set_threshold(1.4);
  set_threshold(1.5);
  int warnings = 0;
  for (const auto& l : page_.of_type("log"))
    if (l["message"].get<std::string>().find("drafts are off") != std::string::npos) {
      ++warnings;
      EXPECT_THAT(l["message"].get<std::string>(), HasSubstr(library_file_.string()));
    }
  EXPECT_EQ(warnings, 1);
  EXPECT_EQ(text_doc()["components"]["sense"]["params"]["threshold"], 1.5);
  send({{"type", "library_list"}, {"id", 2}});
  EXPECT_THAT(errors(), HasSubstr("not an SQLite database"));
}

}  // namespace
}  // namespace morphomap::host::studio
