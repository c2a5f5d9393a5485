// The tearing cloth end to end: a simulated cloth (the example's scene), the core pack's
// clusterer, sensor, selector, modifier, updater and animator, through the real engine.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/scene_json.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_fabric_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const PackRegistry& core_packs() {
  static const PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_TEST_PACK_DIR);
    return r;
  }();
  return registry;
}

/// The example's scene, simulated here (not read from the cache shipped beside the model).
std::shared_ptr<const MotionSource> cloth_motion() {
  static const auto motion = std::make_shared<const AnimationFunctionsSet>(
      simulate(load_scene(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / "scene.json")));
  return motion;
}

Model fabric_model(const ParamOverrides& overrides = {}) {
  Model model =
      load_model(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / "model.json", core_packs(), overrides);
  model.motion = cloth_motion();
  return model;
}

struct Outcome {
  std::uint64_t unsews = 0;
  double max_stretch = 0.0;
  std::size_t components = 0;
};

/// Runs the whole model frame by frame, checking the map after every frame.
Outcome run_checked(const Model& model, const std::string& name) {
  RunOptions options(temp_dir(name));
  options.check = true;
  Engine engine(model, options);
  engine.initialise();
  Outcome o;
  while (engine.step()) {
    const auto validity = engine.state().gmap->validate();
    EXPECT_TRUE(validity.ok) << name << " frame " << engine.records().back().frame << ": "
                             << validity.rule << ": " << validity.message;
    o.max_stretch =
        std::max(o.max_stretch, std::any_cast<double>(engine.outlet("sense", "max_stretch").value));
  }
  const GMap& map = *engine.state().gmap;
  o.unsews = map.events().unsews;
  o.components = count_cells(map, map.dimension() + 1);
  return o;
}

TEST(FabricTearing, MapIsValidEveryFrameAndTheClothEndsInTwoPieces) {
  const Outcome o = run_checked(fabric_model(), "example");
  EXPECT_EQ(o.components, 2u);
  EXPECT_EQ(o.unsews, 14u);  // one column of 14 edges, between quad columns 9 and 10
}

TEST(FabricTearing, LipsAreDistinctVertexCellsWithTheirOwnPositions) {
  const Model model = fabric_model();
  Engine engine(model, RunOptions(temp_dir("lips")));
  engine.initialise();
  while (engine.step()) {
  }
  GMap& map = *engine.state().gmap;
  auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
  auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  // vertex cells grouped by where they started
  std::map<std::tuple<float, float, float>, std::vector<Dart>> by_rest;
  foreach_cell(map, kVertex, [&](Dart v) {
    const glm::vec3 r = rest[v];
    by_rest[{r.x, r.y, r.z}].push_back(v);
  });
  std::size_t split = 0;
  for (const auto& [where, cells] : by_rest) {
    if (cells.size() < 2) continue;
    ++split;
    ASSERT_EQ(cells.size(), 2u);
    EXPECT_FLOAT_EQ(std::get<0>(where), 1.0f);  // on the line x = 10 * 0.1 between the two pieces
    EXPECT_NE(map.cell_id(kVertex, cells[0]), map.cell_id(kVertex, cells[1]));
    EXPECT_GT(glm::distance(position[cells[0]], position[cells[1]]),
              0.05f);  // the lips have moved apart
  }
  EXPECT_EQ(split, 15u);  // every grid point of the torn column of edges, both ends included
}

TEST(FabricTearing, LowerThresholdsNeverTearLessAndAboveTheMaximumNothingTears) {
  std::uint64_t previous = ~std::uint64_t{0};
  for (const char* threshold : {"1.05", "1.15", "1.25", "1.5", "2.5"}) {
    const Outcome o =
        run_checked(fabric_model({{"sense.threshold", threshold}}), std::string("t") + threshold);
    EXPECT_LE(o.unsews, previous) << "threshold " << threshold;
    previous = o.unsews;
  }
  EXPECT_GT(previous, 0u);
  // the maximum stretch of every candidate pair over the whole motion, sensed without tearing
  const Outcome untorn = run_checked(fabric_model({{"sense.threshold", "1e20"}}), "untorn");
  ASSERT_EQ(untorn.unsews, 0u);
  ASSERT_GT(untorn.max_stretch, 1.5);
  const Outcome none = run_checked(
      fabric_model({{"sense.threshold", std::to_string(untorn.max_stretch * 1.001)}}), "above");
  EXPECT_EQ(none.unsews, 0u);
  EXPECT_EQ(none.components, 1u);
}

TEST(ClusterAverage, ARigidTranslationOfTheMotionTranslatesEveryVertexByExactlyThatVector) {
  const auto dir = temp_dir("rigid");
  const auto file = dir / "model.json";
  std::ofstream(file) << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 2},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": 5, "height": 3, "cell_size": 1}},
      "cluster": {"type": "core.PerCell"},
      "animate": {"type": "core.ClusterAverage"}
    },
    "lines": {"initial_geometry": ["grid"], "initial_clustering": ["cluster"], "animation": ["animate"]}
  })";
  Model model = load_model(file, core_packs());
  // one point per quad centre, translated rigidly by t (frame 1) and 2 t (frame 2)
  const glm::vec3 t(2.0f, -3.0f, 0.5f);
  MotionInfo info;
  info.points = 15;
  info.frames = 3;
  auto afs = std::make_shared<AnimationFunctionsSet>(info);
  for (std::uint32_t f = 0; f < 3; ++f)
    for (std::uint32_t y = 0; y < 3; ++y)
      for (std::uint32_t x = 0; x < 5; ++x)
        afs->set_point(f, y * 5 + x,
                       glm::vec3(x + 0.5f, y + 0.5f, 0.0f) + static_cast<float>(f) * t);
  model.motion = afs;
  Engine engine(model, RunOptions(dir));
  engine.initialise();
  for (int f = 1; engine.step(); ++f) {
    GMap& map = *engine.state().gmap;
    auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
    auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
    std::size_t vertices = 0;
    foreach_cell(map, kVertex, [&](Dart v) {
      ++vertices;
      const glm::vec3 moved = position[v] - rest[v];
      const glm::vec3 expected = static_cast<float>(f - 1) * t;
      EXPECT_EQ(moved.x, expected.x);
      EXPECT_EQ(moved.y, expected.y);
      EXPECT_EQ(moved.z, expected.z);
    });
    EXPECT_EQ(vertices, 24u);
  }
}

}  // namespace
}  // namespace morphomap::host
