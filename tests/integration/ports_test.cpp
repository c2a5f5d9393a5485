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
    auto by = e.by_pointer();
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
    auto by = e.by_pointer();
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

// --- control flow: structured blocks compiled to flow.* steps ---------------------------------

TEST_F(PortsTest, IfThenElseTakesOneBranchPerFrame) {
  // frames 0..4: below(limit 2) on the frame number: then-branch for frames 0, 1; else for 2, 3, 4
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 4},
    "components": {
      "frame": { "type": "testpack.Counter" },
      "below": { "type": "testpack.Below", "params": { "limit": 2 }, "inputs": { "value": "frame.value" } },
      "yes": { "type": "testpack.Collect", "inputs": { "value": "frame.value" } },
      "no": { "type": "testpack.Collect", "inputs": { "value": "frame.value" } },
      "after": { "type": "testpack.Collect", "inputs": { "value": "frame.value" } }
    },
    "lines": { "modification": ["frame", "below", { "if": "below.yes", "then": ["yes"], "else": ["no"] }, "after"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  engine.run();
  EXPECT_EQ(value<Ints>(engine.outlet("yes", "all")), (Ints{0, 1}));
  EXPECT_EQ(value<Ints>(engine.outlet("no", "all")), (Ints{2, 3, 4}));
  EXPECT_EQ(value<Ints>(engine.outlet("after", "all")), (Ints{0, 1, 2, 3, 4}));
}

TEST_F(PortsTest, WhileAndDoWhileLoopWithinAFrame) {
  // while: tick 1, 2, 3 pass (below 4), tick 4 ends the loop: the body runs 3 times a frame.
  // do_while: the body runs, then tick; it goes on while tick < 3: 3 runs a frame.
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 1},
    "components": {
      "tick": { "type": "testpack.Tick" },
      "below": { "type": "testpack.Below", "params": { "limit": 4 }, "inputs": { "value": "tick.count" } },
      "body": { "type": "testpack.Collect", "inputs": { "value": "tick.count" } },
      "tick2": { "type": "testpack.Tick" },
      "below2": { "type": "testpack.Below", "params": { "limit": 3 }, "inputs": { "value": "tick2.count" } },
      "body2": { "type": "testpack.Collect" }
    },
    "lines": {
      "modification": [ { "while": "below.yes", "test": ["tick", "below"], "do": ["body"] } ],
      "animation": [ "tick2", "below2", { "do_while": "below2.yes", "do": ["body2", "tick2", "below2"] } ]
    }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  engine.run();
  EXPECT_EQ(value<Ints>(engine.outlet("body", "all")), (Ints{1, 2, 3, 1, 2, 3}));
  EXPECT_EQ(value<Ints>(engine.outlet("body2", "all")).size(), 2u * 2);  // ticks 2, 3 after the first: 2 runs a frame
}

TEST_F(PortsTest, ForEachVisitsEveryElementOfAList) {
  // the counter's list of frames seen grows by one a frame; foreach visits all of it every frame
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 5, "last": 7},
    "components": {
      "count": { "type": "testpack.Counter" },
      "visit": { "type": "testpack.Collect", "inputs": { "value": "item.element" } }
    },
    "lines": { "modification": ["count", { "foreach": "count.seen", "as": "item", "do": ["visit"] }] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  engine.run();
  EXPECT_EQ(value<Ints>(engine.outlet("visit", "all")), (Ints{5, 5, 6, 5, 6, 7}));
}

TEST_F(PortsTest, ALoopThatNeverEndsIsStoppedWithAClearError) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"], "frames": {"first": 0, "last": 3},
    "components": {
      "tick": { "type": "testpack.Tick" },
      "below": { "type": "testpack.Below", "params": { "limit": 1000000000 }, "inputs": { "value": "tick.count" } }
    },
    "lines": { "modification": ["tick", "below", { "do_while": "below.yes", "do": ["tick", "below"] }] }
  })");
  const Model m = load_model(file, packs);
  RunOptions o{dir / "out", nullptr};
  o.max_steps_per_line = 1000;
  Engine engine(m, o);
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(e.frame(), 0);
    EXPECT_THAT(e.what(), HasSubstr("ran 1000 steps without reaching its end"));
    EXPECT_THAT(e.what(), HasSubstr("modification#1:do_while"));
    EXPECT_THAT(e.what(), HasSubstr("--max-steps"));
  }
}

TEST_F(PortsTest, MalformedBlocksAreReportedWithTheirPointer) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": { "c": { "type": "testpack.Counter" } },
    "lines": { "modification": [
      { "if": "c" },
      { "while": "c.value", "do": ["ghost"] },
      { "foreach": "c.seen", "do": [] },
      { "repeat": 3 },
      { "if": "c.value", "then": ["c"], "otherwise": ["c"] }
    ] }
  })");
  try {
    load_model(file, packs);
    FAIL();
  } catch (const ModelError& e) {
    auto by = e.by_pointer();
    EXPECT_THAT(by["/lines/modification/0/if"], HasSubstr("expected \"instance.outlet\""));
    EXPECT_THAT(by["/lines/modification/1/do/0"], HasSubstr("no component instance 'ghost'"));
    EXPECT_THAT(by["/lines/modification/2/as"], HasSubstr("expected the name of the loop's element"));
    EXPECT_THAT(by["/lines/modification/3"], HasSubstr("expected a component instance name or a block"));
    EXPECT_THAT(by["/lines/modification/4/otherwise"], HasSubstr("unknown key in this block"));
  }
}

TEST_F(PortsTest, AConditionOfTheWrongTypeIsATypeMismatchAtTheBlock) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": { "c": { "type": "testpack.Counter" }, "x": { "type": "testpack.Collect" } },
    "lines": { "modification": ["c", { "if": "c.value", "then": ["x"] }] }
  })");
  try {
    load_model(file, packs);
    FAIL();
  } catch (const ModelError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].pointer, "/lines/modification/1/if");
    EXPECT_THAT(e.diagnostics()[0].message, HasSubstr("takes bool"));
    EXPECT_THAT(e.diagnostics()[0].message, HasSubstr("gives int"));
  }
}

TEST_F(PortsTest, ThePhysicsPackMakesTheMotionInsideTheRun) {
  packs.add_directory(MORPHOMAP_TEST_PACK_DIR);
  ASSERT_NE(packs.find_pack("physics"), nullptr) << ::testing::PrintToString(packs.diagnostics());
  std::ofstream(dir / "scene.json") << R"({
    "morphomap_scene": 1, "frames": 6, "frame_rate": 24, "substeps": 4, "gravity": [0, 0, 0],
    "masses": [{"position": [0, 0, 0], "velocity": [24, 0, 0]}, {"position": [5, 0, 0], "fixed": true}]
  })";
  const auto file = model(R"({
    "morphomap": 1, "packs": ["physics", "testpack"], "frames": {"first": 0, "last": 5},
    "inputs": { "scene": "scene.json" },
    "components": {
      "sim": { "type": "physics.Simulate", "params": { "save": true } },
      "probe": { "type": "testpack.MotionProbe" }
    },
    "lines": { "initial_geometry": ["sim"], "modification": ["probe"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  while (engine.step()) {
    // a free mass at 24 units/s, 24 frames/s, no force: one unit a frame
    EXPECT_EQ(value<std::int64_t>(engine.outlet("probe", "points")), 2);
    EXPECT_NEAR(value<double>(engine.outlet("probe", "x0")), static_cast<double>(engine.state().frame.current), 1e-4);
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "motion.pc2"));
}

TEST_F(PortsTest, ReadingMotionThatIsNotThereSaysWhatToWrite) {
  const auto file = model(R"({
    "morphomap": 1, "packs": ["testpack"],
    "components": { "probe": { "type": "testpack.MotionProbe" } },
    "lines": { "modification": ["probe"] }
  })");
  const Model m = load_model(file, packs);
  Engine engine(m, {dir / "out", nullptr});
  try {
    engine.run();
    FAIL();
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the model has no motion"));
  }
}

}  // namespace
}  // namespace morphomap::host
