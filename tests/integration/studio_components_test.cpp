// The studio's component editor without sockets (studio_session_components.cpp): components
// created and opened in a packs folder, the names in scope for their spec, a spec's problems at
// their lines, and a build whose failure changes nothing else. (A build that compiles needs an
// installed SDK: the browser test tests/browser/component_editor.test.mjs does that one.)

#include <algorithm>
#include <chrono>
#include <thread>

#include <gmock/gmock.h>

#include "studio_test_support.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::RecordingPage;
using ::testing::HasSubstr;

class StudioComponentsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fabric_copy(::testing::UnitTest::GetInstance()->current_test_info()->name());
    session_ = std::make_unique<StudioSession>(
        test::studio_packs(), StudioOptions{dir_ / "model.json", dir_ / "out", dir_ / "packs"});
    session_->attach(page_);
  }
  void TearDown() override {
    session_->detach(page_);
    session_.reset();
    fs::remove_all(dir_);
  }
  void send(const json& m) { session_->handle(page_, m.dump()); }
  std::vector<std::string> scope_names(const json& message) const {
    std::vector<std::string> names;
    for (const auto& s : message["scope"]) names.push_back(s["name"]);
    return names;
  }

  fs::path dir_;
  RecordingPage page_;
  std::unique_ptr<StudioSession> session_;
};

TEST_F(StudioComponentsTest, HelloNamesThePacksFolder) {
  const json hello = page_.last("hello");
  ASSERT_TRUE(hello.contains("workshop"));
  EXPECT_EQ(hello["workshop"]["packs_dir"], (dir_ / "packs").string());
  EXPECT_TRUE(hello["workshop"]["components"].empty());
  EXPECT_FALSE(hello["workshop"]["building"].get<bool>());
}

TEST_F(StudioComponentsTest, ANewComponentIsAPackFolderWithASpecAndASnippet) {
  page_.clear();
  send({{"type", "component_new"},
        {"id", 1},
        {"pack", "lab"},
        {"name", "Probe"},
        {"family", "sensor"}});
  const json source = page_.last("component_source");
  ASSERT_FALSE(source.is_null()) << page_.last("error").dump();
  EXPECT_EQ(source["spec_format"], "xml");
  const fs::path pack = dir_ / "packs" / "lab";
  EXPECT_TRUE(fs::exists(pack / "CMakeLists.txt"));
  EXPECT_EQ(source["spec_file"], (pack / "component_specs/lab/Probe.xml").string());
  EXPECT_EQ(source["spec"], test::file_text(pack / "component_specs/lab/Probe.xml"));
  EXPECT_EQ(source["snippet"], test::file_text(pack / "component_specs/lab/Probe.cpp"));
  // what the scaffold's spec declares: one parameter, one outlet, reads gmap and frame
  EXPECT_EQ(scope_names(source), (std::vector<std::string>{"param.gain", "out.count", "gmap()",
                                                           "frame()", "context()"}));
  EXPECT_TRUE(source["problems"].empty());
  const json components = page_.last("components");
  ASSERT_EQ(components["workshop"]["components"].size(), 1u);
  EXPECT_FALSE(components["workshop"]["components"][0]["loaded"].get<bool>());

  // a second one with the same name writes nothing over the first
  const std::string before = test::file_text(pack / "component_specs/lab/Probe.cpp");
  send({{"type", "component_new"},
        {"id", 2},
        {"pack", "lab"},
        {"name", "Probe"},
        {"family", "animator"}});
  EXPECT_THAT(page_.last("error")["message"].get<std::string>(), HasSubstr("exists already"));
  EXPECT_EQ(test::file_text(pack / "component_specs/lab/Probe.cpp"), before);
}

TEST_F(StudioComponentsTest, NamesThatWouldLeaveThePacksFolderAreRefusedByTheProtocol) {
  page_.clear();
  send({{"type", "component_new"},
        {"id", 1},
        {"pack", "../x"},
        {"name", "Probe"},
        {"family", "sensor"}});
  send({{"type", "component_open"}, {"id", 2}, {"pack", "lab"}, {"name", "../../etc"}});
  ASSERT_EQ(page_.of_type("error").size(), 2u);
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  EXPECT_FALSE(fs::exists(dir_ / "packs"));
}

TEST_F(StudioComponentsTest, TheScopeFollowsTheSpecAndItsProblemsHaveTheirLines) {
  send({{"type", "component_new"}, {"pack", "lab"}, {"name", "Probe"}, {"family", "sensor"}});
  const std::string spec = page_.last("component_source")["spec"];
  std::string reads_motion = spec;
  reads_motion.replace(reads_motion.find("reads=\"gmap frame\""), 18,
                       "reads=\"gmap motion clusters\"");
  const auto inlet_at = reads_motion.find("  <outlet");
  reads_motion.insert(inlet_at, "  <inlet name=\"pairs\" type=\"point_pairs\" doc=\"watched\"/>\n");
  page_.clear();
  send({{"type", "component_check"}, {"pack", "lab"}, {"name", "Probe"}, {"spec", reads_motion}});
  json scope = page_.last("component_scope");
  EXPECT_EQ(scope_names(scope),
            (std::vector<std::string>{"param.gain", "in.pairs", "out.count", "gmap()", "motion()",
                                      "clusters()", "context()"}));
  const auto clusters = std::find_if(scope["scope"].begin(), scope["scope"].end(),
                                     [](const json& s) { return s["name"] == "clusters()"; });
  EXPECT_EQ((*clusters)["cpp_type"], "const morphomap::Clusters&");  // read only: const

  // a default that is not a real, on the spec's third line
  std::string broken = spec;
  broken.replace(broken.find("default=\"1\""), 11, "default=\"one\"");
  const int line = 1 + static_cast<int>(std::count(
                           broken.begin(), broken.begin() + broken.find("default=\"one\""), '\n'));
  send({{"type", "component_check"}, {"pack", "lab"}, {"name", "Probe"}, {"spec", broken}});
  scope = page_.last("component_scope");
  ASSERT_EQ(scope["problems"].size(), 1u) << scope.dump();
  EXPECT_EQ(scope["problems"][0]["line"], line);
  EXPECT_EQ(scope["problems"][0]["file"], "component_specs/lab/Probe.xml");
  EXPECT_THAT(scope["problems"][0]["message"].get<std::string>(), HasSubstr("not a real"));
  // the check writes nothing
  EXPECT_EQ(test::file_text(dir_ / "packs/lab/component_specs/lab/Probe.xml"), spec);
}

TEST_F(StudioComponentsTest, ABuildThatCannotRunSaysWhyAndChangesNothingElse) {
  send({{"type", "component_new"}, {"pack", "lab"}, {"name", "Probe"}, {"family", "sensor"}});
  const json source = page_.last("component_source");
  const std::string edited = source["snippet"].get<std::string>() + "// edited\n";
  page_.clear();
  send({{"type", "component_build"},
        {"id", 5},
        {"pack", "lab"},
        {"name", "Probe"},
        {"spec", source["spec"]},
        {"snippet", edited}});
  ASSERT_TRUE(page_.last("error").is_null()) << page_.last("error").dump();
  // the files are written before the build starts
  EXPECT_EQ(test::file_text(dir_ / "packs/lab/component_specs/lab/Probe.cpp"), edited);
  EXPECT_TRUE(page_.last("components")["workshop"]["building"].get<bool>());
  // a second build while one runs is refused
  send({{"type", "component_build"}, {"id", 6}, {"pack", "lab"}});
  if (session_->building()) {
    EXPECT_THAT(page_.last("error")["message"].get<std::string>(), HasSubstr("a build is running"));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  json result;
  while (result.is_null() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    session_->deliver_background();  // what the server does when the build's thread says so
    result = page_.last("build_result");
  }
  ASSERT_FALSE(result.is_null()) << "no build_result";
  // the test executable is no installed host: there is no SDK to build against, and it says so
  EXPECT_FALSE(result["ok"].get<bool>());
  EXPECT_THAT(result["failure"].get<std::string>(), HasSubstr("MorphoMap"));
  EXPECT_FALSE(session_->building());
  EXPECT_FALSE(page_.last("components")["workshop"]["building"].get<bool>());
  EXPECT_EQ(test::studio_packs().find_pack("lab"), nullptr);
  // the model was not touched: no new model message, its revision as before
  EXPECT_TRUE(page_.last("model").is_null());
  EXPECT_EQ(session_->session_json()["text"], test::file_text(dir_ / "model.json"));
}

}  // namespace
}  // namespace morphomap::host::studio
