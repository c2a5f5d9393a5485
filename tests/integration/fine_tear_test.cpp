// Resolution decoupling (issue 11): a coarse motion drives a fine map through zones
// (core.FloodZones, core.UpdateZones, core.ZoneBorder) and the zone animators
// (core.WeightedClusterAverage, core.InverseDistance, core.ClusterRbf), through the real engine.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <glm/geometric.hpp>

#include "core_components_support.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using test::core_packs;
using test::temp_dir;

const char* const kAnimators[] = {"core.WeightedClusterAverage", "core.InverseDistance",
                                  "core.ClusterRbf"};

// The fine map: 32 x 16 quads of 0.25 (8 x 4 units); every coordinate below is a multiple of
// 1/64, so positions and their sums with the translations used are exact in float.
constexpr unsigned kWidth = 32, kHeight = 16;

/// A model of a quad grid, zones and one animator (plus `extra` components and lines).
Model zone_model(const std::string& name, const std::string& animator, int last_frame,
                 const std::string& extra_components = "", const std::string& extra_lines = "") {
  const auto file = temp_dir(name) / "model.json";
  std::ofstream(file) << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": )"
                      << last_frame << R"(},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": 32, "height": 16, "cell_size": 0.25}},
      "zones": {"type": "core.FloodZones", "params": {"overlap": 4}},
      "animate": {"type": ")"
                      << animator << R"("})" << extra_components << R"(
    },
    "lines": {"initial_geometry": ["grid"], "initial_clustering": ["zones"], "animation": ["animate"])"
                      << extra_lines << R"(}
  })";
  return load_model(file, core_packs());
}

using PointLayout = std::vector<glm::vec3>;

/// Coarse points on a regular 4 x 2 grid, at the centres of 2 x 2 squares.
PointLayout coarse_grid() {
  PointLayout p;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) p.emplace_back(2.0f * x + 1.0f, 2.0f * y + 1.0f, 0.0f);
  return p;
}

/// Scattered points (a fixed pseudo-random layout over the map, snapped to 1/64).
PointLayout scattered() {
  PointLayout p;
  std::uint32_t s = 12345;
  for (int i = 0; i < 13; ++i) {
    s = s * 1664525u + 1013904223u;
    const float x = static_cast<float>((s >> 8) % 512) / 64.0f;
    s = s * 1664525u + 1013904223u;
    const float y = static_cast<float>((s >> 8) % 256) / 64.0f;
    p.emplace_back(x, y, 0.0f);
  }
  return p;
}

/// Frame f of the motion: `move(f, point index, rest position)`.
template <typename Move>
std::shared_ptr<AnimationFunctionsSet> motion_of(const PointLayout& rest, std::uint32_t frames,
                                                 Move move) {
  MotionInfo info;
  info.points = static_cast<std::uint32_t>(rest.size());
  info.frames = frames;
  auto afs = std::make_shared<AnimationFunctionsSet>(info);
  for (std::uint32_t f = 0; f < frames; ++f)
    for (std::uint32_t i = 0; i < info.points; ++i) afs->set_point(f, i, move(f, i, rest[i]));
  return afs;
}

TEST(FineTear, ARigidTranslationTranslatesEveryFineVertexByExactlyThatVector) {
  const glm::vec3 t(0.5f, -0.25f, 0.125f);
  for (const auto& [layout_name, layout] :
       {std::pair{"grid", coarse_grid()}, std::pair{"scattered", scattered()}})
    for (const char* animator : kAnimators) {
      SCOPED_TRACE(std::string(animator) + " on " + layout_name + " points");
      Model model = zone_model("translate", animator, 2);
      model.motion = motion_of(layout, 3, [&](std::uint32_t f, std::uint32_t, glm::vec3 r) {
        return r + static_cast<float>(f) * t;
      });
      Engine engine(model, RunOptions(temp_dir("translate")));
      engine.initialise();
      for (int f = 0; engine.step(); ++f) {
        GMap& map = *engine.state().gmap;
        auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
        auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
        std::size_t vertices = 0, wrong = 0;
        foreach_cell(map, kVertex, [&](Dart v) {
          ++vertices;
          const glm::vec3 expected = rest[v] + static_cast<float>(f) * t;
          if (position[v] != expected) ++wrong;
        });
        EXPECT_EQ(vertices, (kWidth + 1) * (kHeight + 1));
        EXPECT_EQ(wrong, 0u) << "frame " << f;
      }
    }
}

/// The largest distance from the vertex's rest position to the rest position of a point of a
/// cluster of one of its incident faces: no convex combination of those points' displacements
/// can be further than |R - I| times it from the rotated rest shape.
double reach(const GMap& map, const Clusters& clusters, const PointLayout& points, Dart v,
             const glm::vec3& at) {
  double far = 0.0;
  foreach_dart_of_cell(map, kVertex, v, [&](Dart x) {
    for (const std::uint32_t k : clusters.clusters_of_cell(map.cell_id(2, x)))
      for (const std::uint32_t p : clusters.points(k))
        far = std::max(far, static_cast<double>(glm::distance(points[p], at)));
  });
  return far;
}

TEST(FineTear, ARigidRotationKeepsTheFineMapWithinTheStatedToleranceOfTheRotatedRestShape) {
  // a rotation by 0.3 rad about an axis through the map's centre, tilted out of the plane
  const double angle = 0.3;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));
  const glm::dvec3 centre(4.0, 2.0, 0.0);
  const auto rotate = [&](const glm::dvec3& p, double a) {
    const glm::dvec3 r = p - centre;  // Rodrigues
    return centre + r * std::cos(a) + glm::cross(axis, r) * std::sin(a) +
           axis * glm::dot(axis, r) * (1.0 - std::cos(a));
  };
  const double chord = 2.0 * std::sin(angle / 2.0);  // |R - I|
  for (const auto& layout : {coarse_grid(), scattered()})
    for (const char* animator : kAnimators) {
      SCOPED_TRACE(animator);
      Model model = zone_model("rotate", animator, 1);
      model.motion = motion_of(layout, 2, [&](std::uint32_t f, std::uint32_t, glm::vec3 r) {
        return glm::vec3(rotate(glm::dvec3(r), f * angle));
      });
      Engine engine(model, RunOptions(temp_dir("rotate")));
      engine.initialise();
      ASSERT_TRUE(engine.step());
      ASSERT_TRUE(engine.step());
      GMap& map = *engine.state().gmap;
      auto rest = map.attribute<glm::vec3>(kVertex, "rest_position");
      auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
      const bool affine = std::string(animator) == "core.ClusterRbf";
      double worst = 0.0, worst_allowed = 0.0;
      foreach_cell(map, kVertex, [&](Dart v) {
        const double error =
            glm::distance(glm::dvec3(position[v]), rotate(glm::dvec3(rest[v]), angle));
        // RBF with a linear term: affine fields are reproduced, so only rounding is left: float
        // inputs (ulp 1e-6 at 8 units) amplified by the local systems: 2e-5, 20 ulps (1e-6 seen).
        // Averages: the displacement is a convex combination of the points' ones, which differ
        // from the vertex's own by at most |R - I| times their distance (+ float rounding).
        const double allowed =
            affine ? 2e-5 : chord * reach(map, engine.state().clusters, layout, v, rest[v]) + 1e-5;
        EXPECT_LE(error, allowed) << "vertex at " << rest[v].x << ", " << rest[v].y;
        worst = std::max(worst, error);
        worst_allowed = std::max(worst_allowed, allowed);
      });
      // the averages are not exact: the bound is met, not by doing nothing
      if (!affine) {
        EXPECT_GT(worst, 1e-3);
      }
      RecordProperty(std::string(animator) + "_worst_error", std::to_string(worst));
    }
}

// --- tears ------------------------------------------------------------------------------------

const std::string kTearComponents = R"(,
      "sense": {"type": "core.PairDistance", "params": {"threshold": 1.1}},
      "select": {"type": "core.ZoneBorder", "params": {"irregularity": IRREGULARITY, "seed": 7},
                 "inputs": {"pairs": "sense.pairs"}},
      "tear": {"type": "core.Unsew", "params": {"alpha": 2}, "inputs": {"cells": "select.cells"}},
      "regroup": {"type": "core.UpdateZones", "inputs": {"created": "tear.created"}},
      "save": {"type": "core.MeshSequence", "params": {"format": "obj"}})";
const std::string kTearLines = R"(, "modification": ["sense", "select", "tear"],
      "modification_update": ["regroup"], "export": ["save"])";

std::string tear_components(double irregularity) {
  std::string s = kTearComponents;
  s.replace(s.find("IRREGULARITY"), 12, std::to_string(irregularity));
  return s;
}

/// The coarse grid's right half (x > 4) moves right by f / 2 at frame f; the left half stays.
std::shared_ptr<AnimationFunctionsSet> pulled_apart(std::uint32_t frames) {
  return motion_of(coarse_grid(), frames, [](std::uint32_t f, std::uint32_t, glm::vec3 r) {
    return r.x > 4.0f ? r + glm::vec3(0.5f * static_cast<float>(f), 0.0f, 0.0f) : r;
  });
}

/// Independent of ZoneBorder: per face, the zone where its weight is largest (ties: lowest).
std::vector<std::uint32_t> owners(const Clusters& clusters, std::size_t faces) {
  std::vector<std::uint32_t> owner(faces, ~0u);
  for (std::uint32_t c = 0; c < faces; ++c) {
    float best = -1.0f;
    for (std::uint32_t k = 0; k < clusters.size(); ++k) {
      const float w = clusters.cell_weight(k, c);
      if (w > 0.0f && w > best) {
        best = w;
        owner[c] = k;
      }
    }
  }
  return owner;
}

bool left_zone(std::uint32_t k) {
  return k % 4 < 2;
}  // coarse points with x < 4

TEST(FineTear, TornEdgesAreExactlyTheBorderBetweenTheTwoSidesZonesAndTheLipsFollowOnlyTheirSide) {
  for (const char* animator : kAnimators) {
    SCOPED_TRACE(animator);
    Model model = zone_model("tear", animator, 4, tear_components(0.0), kTearLines);
    model.motion = pulled_apart(5);
    Engine engine(model, RunOptions(temp_dir("tear")));
    engine.initialise();
    ASSERT_TRUE(engine.step());  // frame 0: nothing stretched
    const GMap before = *engine.state().gmap;
    ASSERT_EQ(before.events().unsews, 0u);
    const auto owner = owners(engine.state().clusters, before.cell_id_capacity(2));
    // the edges an oracle expects: between a face of a left zone and a face of a right zone
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected;  // (face, face across), sorted
    for (Dart x = 0; x < before.capacity(); ++x) {
      const Dart y = before.alpha(2, x);
      if (y == x) continue;
      const std::uint32_t a = owner[before.cell_id(2, x)], b = owner[before.cell_id(2, y)];
      if (left_zone(a) != left_zone(b))
        expected.emplace(std::min(before.cell_id(2, x), before.cell_id(2, y)),
                         std::max(before.cell_id(2, x), before.cell_id(2, y)));
    }
    ASSERT_FALSE(expected.empty());
    ASSERT_TRUE(engine.step());  // frame 1: the halves part
    const GMap& map = *engine.state().gmap;
    ASSERT_TRUE(map.validate().ok);
    std::set<std::pair<std::uint32_t, std::uint32_t>> torn;
    for (Dart x = 0; x < map.capacity(); ++x)
      if (map.is_free(2, x) && !before.is_free(2, x)) {
        const std::uint32_t a = before.cell_id(2, x), b = before.cell_id(2, before.alpha(2, x));
        torn.emplace(std::min(a, b), std::max(a, b));
      }
    EXPECT_EQ(torn, expected);
    EXPECT_EQ(count_cells(map, 3), 2u);  // the map is in two pieces

    // from now on only the right zones' points move: no vertex of the left piece moves, and
    // the right piece translates with its points exactly
    for (int f = 2; engine.step(); ++f) {
      GMap& now = *engine.state().gmap;
      auto rest = now.attribute<glm::vec3>(kVertex, "rest_position");
      auto position = now.attribute<glm::vec3>(kVertex, kPositionAttribute);
      std::size_t left = 0, right = 0, moved_left = 0, wrong_right = 0;
      foreach_cell(now, kVertex, [&](Dart v) {
        bool on_left = true;  // the side of the faces around v (one piece: all on one side)
        foreach_dart_of_cell(now, kVertex, v,
                             [&](Dart x) { on_left = left_zone(owner[now.cell_id(2, x)]); });
        if (on_left) {
          ++left;
          if (position[v] != rest[v]) ++moved_left;
        } else {
          ++right;
          if (position[v] != rest[v] + glm::vec3(0.5f * static_cast<float>(f), 0.0f, 0.0f))
            ++wrong_right;
        }
      });
      EXPECT_GT(left, 0u);
      EXPECT_GT(right, 0u);
      EXPECT_EQ(moved_left, 0u) << "frame " << f;
      EXPECT_EQ(wrong_right, 0u) << "frame " << f;
    }
  }
}

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs the tearing model to the end; returns every exported file's bytes, frame after frame.
/// `threads` > 0: with at most that many TBB threads.
std::vector<std::vector<char>> tear_run(const std::string& name, double irregularity,
                                        const std::string& animator = "core.ClusterRbf",
                                        int threads = 0) {
  std::optional<tbb::global_control> limit;
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  Model model = zone_model(name, animator, 3, tear_components(irregularity), kTearLines);
  model.motion = pulled_apart(4);
  const auto out = temp_dir(name + "_out");
  Engine engine(model, RunOptions(out));
  engine.run();
  std::vector<std::vector<char>> files;
  for (int f = 0; f <= 3; ++f) {
    char file_name[32];
    std::snprintf(file_name, sizeof file_name, "frame_%04d.obj", f);
    files.push_back(bytes_of(out / file_name));
    EXPECT_FALSE(files.back().empty()) << file_name;
  }
  return files;
}

TEST(FineTear, RaggedTearsAreDeterministicAndDifferFromThePlainBorder) {
  const auto first = tear_run("ragged_a", 0.3);
  const auto second = tear_run("ragged_b", 0.3);
  EXPECT_TRUE(first == second) << "two runs with the same seed wrote different bytes";
  const auto plain = tear_run("plain", 0.0);
  EXPECT_FALSE(first.back() == plain.back()) << "the irregularity changed nothing";
}

TEST(FineTear, OneThreadAndTwoThreadsWriteTheSameFramesWithEveryAnimator) {
  for (const char* animator : kAnimators) {
    SCOPED_TRACE(animator);
    const auto one = tear_run("threads_one", 0.3, animator, 1);
    const auto two = tear_run("threads_two", 0.3, animator, 2);
    EXPECT_TRUE(one == two) << "one thread and two wrote different bytes";
  }
}

TEST(ClusterWeights, FollowTheirCellsThroughInheritAndAreDroppedByAssign) {
  Clusters c;
  c.assign(2, {0, 1, 2}, {0, 1}, {0, 2, 3}, {4, 7, 7});
  EXPECT_FALSE(c.has_cell_weights());
  EXPECT_EQ(c.cell_weight(0, 4), 1.0f);  // unweighted members weigh 1
  EXPECT_EQ(c.cell_weight(1, 4), 0.0f);  // not a member
  EXPECT_THROW(c.set_cell_weights({0.5f, 0.25f}), std::invalid_argument);
  EXPECT_THROW(c.set_cell_weights({0.5f, -1.0f, 1.0f}), std::invalid_argument);
  const auto revision = c.revision();
  c.set_cell_weights({0.5f, 0.25f, 0.75f});
  EXPECT_GT(c.revision(), revision);
  EXPECT_EQ(c.cell_weight(0, 7), 0.25f);
  EXPECT_EQ(c.cell_weight(1, 7), 0.75f);
  // cell 9 comes from 7: it joins both clusters of 7, each with 7's weight there
  const std::pair<std::uint32_t, std::uint32_t> split[] = {{9, 7}};
  EXPECT_EQ(c.inherit(split), 2u);
  ASSERT_TRUE(c.has_cell_weights());
  EXPECT_EQ(c.cell_weight(0, 9), 0.25f);
  EXPECT_EQ(c.cell_weight(1, 9), 0.75f);
  EXPECT_EQ(c.cell_weight(0, 4), 0.5f);  // the others kept theirs
  ASSERT_EQ(c.cell_weights(0).size(), c.cells(0).size());
  c.assign(2, {0, 1}, {0}, {0, 1}, {4});
  EXPECT_FALSE(c.has_cell_weights());
  EXPECT_TRUE(c.cell_weights(0).empty());
}

}  // namespace
}  // namespace morphomap::host
