// Driving the engine finer than a frame: one line or one component at a time, with the outlets,
// the map and the records inspectable between steps (what a debugger needs).
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

struct Stepping : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() / ("morphomap_stepping_test_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    registry.add_directory(MORPHOMAP_TEST_PACK_DIR);
    registry.add_directory(MORPHOMAP_TEST_TEST_PACK_DIR);
    std::ofstream(dir / "model.json") << R"({
      "morphomap": 1, "packs": ["core", "testpack"], "frames": {"first": 0, "last": 2},
      "components": {
        "grid": { "type": "core.QuadGrid", "params": { "width": 4, "height": 3 } },
        "count": { "type": "testpack.Counter", "params": { "scale": 3 } },
        "acc": { "type": "testpack.Accumulate" },
        "collect": { "type": "testpack.Collect", "inputs": { "value": "count.value" } }
      },
      "lines": { "initial_geometry": ["grid"], "frame_updaters": ["count", "acc"], "export": ["collect"] }
    })";
    model = load_model(dir / "model.json", registry);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::int64_t int_outlet(Engine& e, const std::string& instance, const std::string& outlet) {
    return std::any_cast<std::int64_t>(e.outlet(instance, outlet).value);
  }

  fs::path dir;
  PackRegistry registry;
  Model model;
};

TEST_F(Stepping, OneComponentAtATimeInLineOrderWithStateBetweenSteps) {
  Engine engine(model, RunOptions(dir / "out"));
  EnginePosition p = engine.position();
  EXPECT_FALSE(p.initialised);
  EXPECT_EQ(p.line, "initial_geometry");
  EXPECT_EQ(p.instance, "grid");
  EXPECT_EQ(engine.map_statistics().darts, 0u);

  ASSERT_TRUE(engine.step_component());  // grid: a 4 x 3 quad grid, 8 darts per quad
  p = engine.position();
  EXPECT_TRUE(p.initialised);
  EXPECT_EQ(p.instance, "");  // between frames: frame 0 has not started
  EXPECT_EQ(p.frame, 0);
  const MapStatistics m = engine.map_statistics();
  EXPECT_EQ(m.darts, 8u * 4 * 3);
  // vertices (w+1)(h+1), edges w(h+1) + (w+1)h, faces w h, one connected component
  EXPECT_EQ(m.cells, (std::vector<std::size_t>{20, 31, 12, 1}));

  const std::vector<std::string> order = {"count", "acc", "collect"};
  for (long long frame = 0; frame <= 2; ++frame)
    for (std::size_t i = 0; i < order.size(); ++i) {
      ASSERT_TRUE(engine.step_component());
      p = engine.position();
      if (i + 1 < order.size()) {
        EXPECT_EQ(p.instance, order[i + 1]) << "frame " << frame;
        EXPECT_EQ(p.frame, frame);
        EXPECT_EQ(engine.records().size(),
                  static_cast<std::size_t>(frame));  // the frame is still open
      } else {
        EXPECT_EQ(p.instance, "");
        EXPECT_EQ(engine.records().size(),
                  static_cast<std::size_t>(frame + 1));  // closed with its last step
      }
      if (i == 0) {
        EXPECT_EQ(int_outlet(engine, "count", "value"), 3 * frame);
      }
    }
  EXPECT_TRUE(engine.position().done);
  EXPECT_FALSE(engine.step_component());
  EXPECT_FALSE(engine.step());
  EXPECT_EQ(std::any_cast<Ints>(engine.outlet("collect", "all").value), (Ints{0, 3, 6}));
}

TEST_F(Stepping, OneLineAtATime) {
  Engine engine(model, RunOptions(dir / "out"));
  ASSERT_TRUE(engine.step_line());  // initial_geometry
  EXPECT_TRUE(engine.position().initialised);
  EXPECT_GT(engine.map_statistics().darts, 0u);
  ASSERT_TRUE(engine.step_line());  // frame 0: frame_updaters (count, acc)
  EXPECT_EQ(engine.position().line, "export");
  EXPECT_EQ(int_outlet(engine, "acc", "sum"), 0);
  EXPECT_TRUE(std::any_cast<Ints>(engine.outlet("collect", "all").value).empty());
  ASSERT_TRUE(engine.step_line());  // export, which closes frame 0
  EXPECT_EQ(engine.records().size(), 1u);
  EXPECT_EQ(engine.position().instance, "");
  ASSERT_TRUE(engine.step_line());  // frame 1: frame_updaters
  EXPECT_EQ(int_outlet(engine, "acc", "sum"), 1);
  EXPECT_EQ(engine.records().size(), 1u);
}

TEST_F(Stepping, AFrameStepFinishesAFrameStartedFinerAndTheRunMatchesAnUnsteppedOne) {
  Engine whole(model, RunOptions(dir / "whole"));
  whole.run();
  Engine mixed(model, RunOptions(dir / "mixed"));
  ASSERT_TRUE(mixed.step_component());  // grid
  ASSERT_TRUE(mixed.step_component());  // frame 0: count
  ASSERT_TRUE(mixed.step());            // the rest of frame 0
  EXPECT_EQ(mixed.records().size(), 1u);
  EXPECT_EQ(mixed.position().frame, 1);
  ASSERT_TRUE(mixed.step_line());
  mixed.run();
  ASSERT_EQ(mixed.records().size(), whole.records().size());
  EXPECT_EQ(std::any_cast<Ints>(mixed.outlet("collect", "all").value),
            std::any_cast<Ints>(whole.outlet("collect", "all").value));
  EXPECT_EQ(int_outlet(mixed, "acc", "sum"), 0 + 1 + 2);
  for (std::size_t i = 0; i < whole.records().size(); ++i) {
    EXPECT_EQ(mixed.records()[i].frame, whole.records()[i].frame);
    EXPECT_EQ(mixed.records()[i].line_ms.size(),
              whole.records()[i].line_ms.size());  // every frame line
  }
}

TEST_F(Stepping, AFrameWithoutComponentsIsOneStep) {
  std::ofstream(dir / "empty.json") << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 5, "last": 7},
    "components": { "grid": { "type": "core.QuadGrid" } }, "lines": { "initial_geometry": ["grid"] }
  })";
  const Model empty = load_model(dir / "empty.json", registry);
  Engine engine(empty, RunOptions(dir / "out"));
  ASSERT_TRUE(engine.step_component());  // grid
  for (std::size_t n = 1; n <= 3; ++n) {
    ASSERT_TRUE(engine.step_component());
    EXPECT_EQ(engine.records().size(), n);
    EXPECT_EQ(engine.records().back().frame, 4 + static_cast<long long>(n));
  }
  EXPECT_FALSE(engine.step_component());
}

}  // namespace
}  // namespace morphomap::host
