// The tearing cloth end to end: a simulated cloth (the example's scene), the core pack's
// clusterer, sensor, selector, modifier, updater and animator, through the real engine.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core_components_support.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/scene_json.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using test::core_packs;
using test::temp_dir;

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

// --- every fabric model of the example: model.json and the *.model.json beside it -------------

const char* const kFabricModels[] = {"model.json", "two_tears.model.json", "micro_tears.model.json",
                                     "serrations.model.json"};

/// A fabric model as it is shipped: it simulates its own scene (physics.Simulate).
Model shipped_model(const std::string& file, const ParamOverrides& overrides = {}) {
  return load_model(fs::path(MORPHOMAP_TEST_FABRIC_DIR) / file, core_packs(), overrides);
}

std::string test_name(const std::string& file) {
  return file.substr(0, file.find('.'));
}

/// Runs the model to its end, checking the map after every frame, and the frame's record (whose
/// census carries the components through the tears) against a traversal; the engine is kept for
/// inspection.
std::unique_ptr<Engine> run_to_end(const Model& model, const std::string& name) {
  RunOptions options(temp_dir(name));
  options.check = true;
  auto engine = std::make_unique<Engine>(model, options);
  engine->initialise();
  while (engine->step()) {
    const GMap& map = *engine->state().gmap;
    const auto validity = map.validate();
    const auto frame = engine->records().back().frame;
    EXPECT_TRUE(validity.ok) << name << " frame " << frame << ": " << validity.rule << ": "
                             << validity.message;
    EXPECT_EQ(engine->records().back().cells, cell_counts(map)) << name << " frame " << frame;
  }
  return engine;
}

/// The torn polylines of a cloth: the connected components of the graph of torn edges. A torn
/// edge is an edge free for alpha_2 that lies inside the cloth, i.e. not on the border of the
/// rectangle the grid started as (those edges were free from the start). Two torn edges are
/// connected when they share a vertex — a grid point, identified by its rest position, so the two
/// lips of one tear (distinct vertex and edge cells after the unsew) make one polyline, and two
/// tears meet only where they touch. Positions are snapped to the grid of cell `cell`.
std::size_t torn_polylines(GMap& map, float cell) {
  auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
  glm::vec3 low(INFINITY), high(-INFINITY);
  foreach_cell(map, kVertex, [&](Dart v) {
    low = glm::min(low, rest[v]);
    high = glm::max(high, rest[v]);
  });
  using GridPoint = std::pair<long, long>;
  const auto grid_point = [&](Dart v) {
    return GridPoint{std::lround(rest[v].x / cell), std::lround(rest[v].y / cell)};
  };
  const GridPoint lo{std::lround(low.x / cell), std::lround(low.y / cell)};
  const GridPoint hi{std::lround(high.x / cell), std::lround(high.y / cell)};
  std::map<GridPoint, std::size_t> index;
  std::vector<std::size_t> parent;
  const auto node = [&](GridPoint p) {
    const auto [it, added] = index.try_emplace(p, parent.size());
    if (added) parent.push_back(parent.size());
    return it->second;
  };
  const std::function<std::size_t(std::size_t)> root = [&](std::size_t x) {
    return parent[x] == x ? x : parent[x] = root(parent[x]);
  };
  foreach_cell(map, kEdge, [&](Dart e) {
    if (!map.is_free(2, e)) return;
    const GridPoint a = grid_point(e), b = grid_point(map.alpha(0, e));
    const bool on_border =
        (a.first == b.first && (a.first == lo.first || a.first == hi.first)) ||
        (a.second == b.second && (a.second == lo.second || a.second == hi.second));
    if (on_border) return;
    parent[root(node(a))] = root(node(b));
  });
  std::size_t polylines = 0;
  for (std::size_t x = 0; x < parent.size(); ++x) polylines += root(x) == x;
  return polylines;
}

class EveryFabricModel : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryFabricModel, MapIsValidAfterEveryFrameAndTheLipsOfItsTearsAreDistinctVertexCells) {
  const std::string file = GetParam();
  auto engine = run_to_end(shipped_model(file), "every_" + test_name(file));
  GMap& map = *engine->state().gmap;
  EXPECT_GT(map.events().unsews, 0u) << file << " tore nothing";
  auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
  auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::map<std::tuple<float, float, float>, std::vector<Dart>> by_rest;
  foreach_cell(map, kVertex, [&](Dart v) {
    const glm::vec3 r = rest[v];
    by_rest[{r.x, r.y, r.z}].push_back(v);
  });
  std::size_t split = 0;
  for (const auto& [where, cells] : by_rest) {
    if (cells.size() < 2) continue;
    ++split;
    // every lip of the grid point is its own vertex cell, at its own place
    std::set<std::uint32_t> ids;
    for (const Dart v : cells) ids.insert(map.cell_id(kVertex, v));
    EXPECT_EQ(ids.size(), cells.size()) << file;
    for (std::size_t i = 0; i < cells.size(); ++i)
      for (std::size_t j = i + 1; j < cells.size(); ++j)
        EXPECT_NE(position[cells[i]], position[cells[j]])
            << file << ": two lips of the grid point (" << std::get<0>(where) << ", "
            << std::get<1>(where) << ") share a position";
  }
  EXPECT_GT(split, 0u) << file << ": no grid point was split by a tear";
}

INSTANTIATE_TEST_SUITE_P(FabricTearing, EveryFabricModel, ::testing::ValuesIn(kFabricModels),
                         [](const auto& model) { return test_name(model.param); });

TEST(FabricTearing, TwoTearsEndsWithAtLeastTwoSeparateTornPolylinesInOnePiece) {
  auto engine = run_to_end(shipped_model("two_tears.model.json"), "two_tears_polylines");
  GMap& map = *engine->state().gmap;
  EXPECT_GE(torn_polylines(map, 0.1f), 2u);
  // the tears stay apart: the cloth is torn, not cut in two
  EXPECT_EQ(count_cells(map, map.dimension() + 1), 1u);
}

TEST(FabricTearing, HoleToFractureIsOneTornPolyline) {
  // the oracle's other side: one tear through the band is one polyline, whatever its length
  auto engine = run_to_end(shipped_model("model.json"), "hole_polylines");
  EXPECT_EQ(torn_polylines(*engine->state().gmap, 0.1f), 1u);
}

/// Edges torn (alpha_2 unsews) by the whole run of a shipped model with a sensing threshold.
std::uint64_t tears_at(const std::string& file, const std::string& threshold) {
  const auto engine = run_to_end(shipped_model(file, {{"sense.threshold", threshold}}),
                                 test_name(file) + "_t" + threshold);
  return engine->state().gmap->events().unsews;
}

TEST(FabricTearing, LowerThresholdsNeverTearLessOnTheTwoTearsAndMicroTearsMotions) {
  for (const std::string file : {"two_tears.model.json", "micro_tears.model.json"}) {
    std::uint64_t previous = ~std::uint64_t{0};
    for (const char* threshold : {"1.05", "1.2", "1.5", "2.5"}) {
      const std::uint64_t tears = tears_at(file, threshold);
      EXPECT_LE(tears, previous) << file << ", threshold " << threshold;
      previous = tears;
    }
    EXPECT_EQ(tears_at(file, "1e20"), 0u) << file;
  }
}

}  // namespace
}  // namespace morphomap::host
