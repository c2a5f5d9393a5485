// Ports through the engine: wiring by name, values kept until the component runs again,
// optional inlets, type checks at load time, and errors raised inside a generated component.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct PortsTest : ::testing::Test {
  PackRegistry packs;
  fs::path dir;
  void SetUp() override {
    packs.add_directory(MORPHOMAP_TEST_TEST_PACK_DIR);
    ASSERT_NE(packs.find_pack("testpack"), nullptr) << ::testing::PrintToString(packs.diagnostics());
    dir = fs::temp_directory_path() /
          ("morphomap_ports_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
           std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path model(const std::string& text) {
    std::ofstream(dir / "model.json") << text;
    return dir / "model.json";
  }
  template <class T>
  static const T& value(const PortSlot& slot) {
    return std::any_cast<const T&>(slot.value);
  }
};

TEST_F(PortsTest, AnInletReadsTheCurrentValueOfItsOutlet) {
  // count runs every frame; double reads it in a later line of the same frame
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 1, "last": 4},
    "components": {
      "count": { "type": "testpack.Counter", "params": { "scale": 3 } },
      "double": { "type": "testpack.Doubler", "inputs": { "value": "count.value" } }
    },
    "lines": { "modification": ["count"], "animation": ["double"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  while (engine.step()) {
    const long long f = engine.state().frame.current;
    EXPECT_EQ(value<std::int64_t>(engine.outlet("count", "value")), 3 * f);
    EXPECT_EQ(value<std::int64_t>(engine.outlet("double", "twice")), 6 * f);
    EXPECT_EQ(value<std::int64_t>(engine.outlet("double", "extra_size")), 0);  // unwired optional inlet: empty
  }
  EXPECT_EQ(value<Ints>(engine.outlet("count", "seen")), (Ints{1, 2, 3, 4}));
}

TEST_F(PortsTest, AnOutletKeepsItsValueUntilItsComponentRunsAgain) {
  // count runs once (initial line); double reads the same value every frame
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 5, "last": 7},
    "components": {
      "count": { "type": "testpack.Counter" },
      "double": { "type": "testpack.Doubler", "inputs": { "value": "count.value", "extra": "count.seen" } }
    },
    "lines": { "initial_geometry": ["count"], "animation": ["double"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  while (engine.step()) {
    EXPECT_EQ(value<std::int64_t>(engine.outlet("double", "twice")), 10);  // frame 5, as initialised
    EXPECT_EQ(value<std::int64_t>(engine.outlet("double", "extra_size")), 1);
  }
}

TEST_F(PortsTest, WiringProblemsAreReportedWithPointersBeforeAnyFrame) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": {
      "count": { "type": "testpack.Counter" },
      "a": { "type": "testpack.Doubler", "inputs": { "value": "count.seen" } },
      "b": { "type": "testpack.Doubler", "inputs": { "value": "nobody.value", "wrong": "count.value" } },
      "c": { "type": "testpack.Doubler", "inputs": { "value": "count.nothing" } },
      "d": { "type": "testpack.Doubler" }
    },
    "lines": { "animation": ["count", "a", "b", "c", "d"] }
  })");
  try {
    load_model(file, packs);
    FAIL();
  } catch (const ModelError& e) {
    std::map<std::string, std::string> by;
    for (const auto& d : e.diagnostics()) by[d.pointer] = d.message;
    EXPECT_THAT(by["/components/a/inputs/value"], HasSubstr("type mismatch"));
    EXPECT_THAT(by["/components/a/inputs/value"], HasSubstr("takes int"));
    EXPECT_THAT(by["/components/a/inputs/value"], HasSubstr("gives ints"));
    EXPECT_THAT(by["/components/b/inputs/value"], HasSubstr("no component instance 'nobody'"));
    EXPECT_THAT(by["/components/b/inputs/wrong"], HasSubstr("has no inlet 'wrong'"));
    EXPECT_THAT(by["/components/c/inputs/value"], HasSubstr("has no outlet 'nothing'"));
    EXPECT_THAT(by["/components/d/inputs/value"], HasSubstr("is not wired and has no default"));
  }
}

TEST_F(PortsTest, AnExceptionInAGeneratedComponentNamesTheInstanceAndTheFrame) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 9},
    "components": { "boom": { "type": "testpack.Thrower", "params": { "at": 4 } } },
    "lines": { "export": ["boom"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(e.frame(), 4);
    EXPECT_EQ(e.instance(), "boom");
    EXPECT_THAT(e.what(), HasSubstr("component 'boom' (testpack.Thrower): deliberate failure"));
  }
}

TEST_F(PortsTest, APacksOwnPortTypeTravelsByItsName) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 3, "last": 3},
    "components": {
      "make": { "type": "testpack.BlobMaker", "params": { "text": "four" } },
      "read": { "type": "testpack.BlobReader", "inputs": { "blob": "make.blob" } },
      "bad":  { "type": "testpack.Doubler", "inputs": { "value": "make.blob" } }
    },
    "lines": { "modification": ["make", "read"] }
  })");
  try {
    load_model(file, packs);
    FAIL();
  } catch (const ModelError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].pointer, "/components/bad/inputs/value");
    EXPECT_THAT(e.diagnostics()[0].message, HasSubstr("gives testpack.blob"));
  }
  std::ofstream(dir / "model.json") << R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 3, "last": 3},
    "components": {
      "make": { "type": "testpack.BlobMaker", "params": { "text": "four" } },
      "read": { "type": "testpack.BlobReader", "inputs": { "blob": "make.blob" } }
    },
    "lines": { "modification": ["make", "read"] }
  })";
  const Model m = load_model(dir / "model.json", packs);
  Engine engine(m, {dir / "out", nullptr});
  engine.run();
  EXPECT_EQ(value<std::int64_t>(engine.outlet("read", "length")), 4 + 3);
}

TEST_F(PortsTest, UndeclaredStateAccessIsRefused) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": { "sneak": { "type": "testpack.Sneaky" } },
    "lines": { "export": ["sneak"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("declares no access to it"));
  }
}

TEST_F(PortsTest, AnInletThatReadsBeforeItsOutletIsWrittenIsRefused) {
  // double runs in modification, count only later in animation: frame 0 would read nothing
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": {
      "count": { "type": "testpack.Counter" },
      "double": { "type": "testpack.Doubler", "inputs": { "value": "count.value", "extra": "count.seen" } },
      "idle": { "type": "testpack.Counter" },
      "late": { "type": "testpack.Doubler", "inputs": { "value": "idle.value" } }
    },
    "lines": { "modification": ["double", "late"], "animation": ["count"] }
  })");
  try {
    load_model(file, packs);
    FAIL();
  } catch (const ModelError& e) {
    std::map<std::string, std::string> by;
    for (const auto& d : e.diagnostics()) by[d.pointer] = d.message;
    EXPECT_THAT(by["/components/double/inputs/value"], HasSubstr("before 'count' first writes it (line animation)"));
    EXPECT_EQ(by.count("/components/double/inputs/extra"), 0u) << "an optional inlet may read an empty value";
    EXPECT_THAT(by["/components/late/inputs/value"], HasSubstr("'idle' runs in no line"));
    EXPECT_EQ(e.diagnostics().size(), 2u);
  }
}

TEST_F(PortsTest, AFrameRangeWithAStepRunsEverySthFrame) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 100},
    "components": { "count": { "type": "testpack.Counter" } },
    "lines": { "modification": ["count"] }
  })");
  const Model m = load_model(file, packs);
  RunOptions o{dir / "out", nullptr};
  o.first = 10;
  o.last = 20;
  o.frame_step = 4;
  Engine engine(m, o);
  EXPECT_EQ(engine.frame_count(), 3);
  engine.run();
  EXPECT_EQ(value<Ints>(engine.outlet("count", "seen")), (Ints{10, 14, 18}));
}

TEST_F(PortsTest, TheModelHashFollowsContentNotLayout) {
  const char* a = R"({"morphomap": 1, "packs": ["testpack"], "components": {"c": {"type": "testpack.Counter"}}, "lines": {}})";
  const char* b = R"({
      "lines": {}, "components": {"c": {"type": "testpack.Counter"}},
      "packs": ["testpack"], "morphomap": 1 })";
  const std::string ha = load_model(model(a), packs).hash;
  const std::string hb = load_model(model(b), packs).hash;
  EXPECT_EQ(ha, hb);
  EXPECT_NE(ha, load_model(model(a), packs, {{"c.scale", "2"}}).hash);
  EXPECT_EQ(ha.size(), 16u);
}

}  // namespace
}  // namespace morphomap::host
