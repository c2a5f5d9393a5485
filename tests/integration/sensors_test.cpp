// The core pack's motion sensors through the real engine, on motions made by hand so that what
// must fire is known without running anything: core.RelativeVelocity, core.Stretch and
// core.PointPairDistances.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core_components_support.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;
using test::core_packs;
using test::temp_dir;
using ::testing::HasSubstr;

/// An AFS of `points` points over `frames` frames at 24 frames per second, point p at frame f
/// where `where(f, p)` says.
std::shared_ptr<AnimationFunctionsSet> motion_of(
    std::uint32_t points, std::uint32_t frames,
    const std::function<glm::vec3(std::uint32_t, std::uint32_t)>& where) {
  MotionInfo info;
  info.points = points;
  info.frames = frames;
  auto afs = std::make_shared<AnimationFunctionsSet>(info);
  for (std::uint32_t f = 0; f < frames; ++f)
    for (std::uint32_t p = 0; p < points; ++p) afs->set_point(f, p, where(f, p));
  return afs;
}

/// A model whose modification line is the one sensor `sensor` (a JSON object), over a 2 x 1 quad
/// grid clustered one point per quad, so the only candidate pair is (0, 1) (cluster neighbours).
Model two_quad_model(const std::string& name, const std::string& sensor, std::uint32_t frames,
                     std::shared_ptr<const MotionSource> motion) {
  const auto dir = temp_dir(name);
  std::ofstream(dir / "model.json") << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": )"
                                    << frames - 1 << R"(},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": 2, "height": 1, "cell_size": 1}},
      "cluster": {"type": "core.PerCell"},
      "sense": )" << sensor << R"(
    },
    "lines": {"initial_geometry": ["grid"], "initial_clustering": ["cluster"], "modification": ["sense"]}
  })";
  Model model = load_model(dir / "model.json", core_packs());
  model.motion = std::move(motion);
  return model;
}

/// The frames at which outlet `outlet` of instance "sense" held a non-empty list of pairs.
std::vector<long long> firing_frames(const Model& model, const std::string& name,
                                     const std::string& outlet = "pairs") {
  Engine engine(model, RunOptions(temp_dir(name + "_run")));
  engine.initialise();
  std::vector<long long> frames;
  while (engine.step())
    if (!std::any_cast<const PointPairs&>(engine.outlet("sense", outlet).value).empty())
      frames.push_back(engine.records().back().frame);
  return frames;
}

// the centres of the two quads of the 2 x 1 grid of cell 1
const glm::vec3 kLeft(0.5f, 0.5f, 0.0f), kRight(1.5f, 0.5f, 0.0f);

TEST(RelativeVelocity, FiresOnAPairMovingApartFastFromItsSecondFrame) {
  // the right point moves away by 0.5 per frame: 12 length units per second at 24 frames/s
  auto motion = motion_of(2, 6, [](std::uint32_t f, std::uint32_t p) {
    return p == 0 ? kLeft : kRight + glm::vec3(0.5f * static_cast<float>(f), 0, 0);
  });
  const Model model = two_quad_model(
      "apart", R"({"type": "core.RelativeVelocity", "params": {"threshold": 10}})", 6, motion);
  EXPECT_EQ(firing_frames(model, "apart"), (std::vector<long long>{1, 2, 3, 4, 5}));
  // 12 per second does not pass a threshold of 13
  const Model slower = two_quad_model(
      "apart13", R"({"type": "core.RelativeVelocity", "params": {"threshold": 13}})", 6, motion);
  EXPECT_TRUE(firing_frames(slower, "apart13").empty());
}

TEST(RelativeVelocity, ARigidlyTranslatedPairNeverFires) {
  const glm::vec3 step(3.0f, -2.0f, 1.0f);  // 84 length units per second, both points
  auto motion = motion_of(2, 6, [&](std::uint32_t f, std::uint32_t p) {
    return (p == 0 ? kLeft : kRight) + static_cast<float>(f) * step;
  });
  for (const char* measure : {"separation", "magnitude"}) {
    const Model model = two_quad_model(
        std::string("rigid_") + measure,
        std::string(
            R"({"type": "core.RelativeVelocity", "params": {"threshold": 0.01, "measure": ")") +
            measure + "\"}}",
        6, motion);
    EXPECT_TRUE(firing_frames(model, std::string("rigid_") + measure).empty()) << measure;
  }
}

TEST(RelativeVelocity, ARigidTurnFiresOnlyOnTheMagnitudeOfTheRelativeVelocity) {
  // the right point turns around the left one at a constant distance, a quarter turn in 5 frames
  auto motion = motion_of(2, 6, [](std::uint32_t f, std::uint32_t p) {
    const float angle = 0.3141593f * static_cast<float>(f);
    return p == 0 ? kLeft : kLeft + glm::vec3(std::cos(angle), std::sin(angle), 0.0f);
  });
  const Model separation = two_quad_model(
      "turn_separation", R"({"type": "core.RelativeVelocity", "params": {"threshold": 0.5}})", 6,
      motion);
  EXPECT_TRUE(firing_frames(separation, "turn_separation").empty());
  // chord 2 sin(0.157) = 0.313 per frame: 7.5 per second
  const Model magnitude = two_quad_model(
      "turn_magnitude",
      R"({"type": "core.RelativeVelocity", "params": {"threshold": 5, "measure": "magnitude"}})", 6,
      motion);
  EXPECT_EQ(firing_frames(magnitude, "turn_magnitude"), (std::vector<long long>{1, 2, 3, 4, 5}));
}

// measure is an enum parameter: an unknown one is refused when the model loads, naming both.
TEST(RelativeVelocity, AnUnknownMeasureIsRefusedByName) {
  auto motion = motion_of(2, 2, [](std::uint32_t, std::uint32_t p) { return p ? kRight : kLeft; });
  try {
    two_quad_model("measure",
                   R"({"type": "core.RelativeVelocity", "params": {"measure": "speedy"}})", 2,
                   motion);
    FAIL() << "an unknown measure loaded";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/components/sense/params/measure"));
    EXPECT_THAT(e.what(), HasSubstr("'speedy' is not one of separation, magnitude"));
  }
}

/// The two quad centres, the right one at `ratio(f)` times the rest distance 1 from the left one.
std::shared_ptr<AnimationFunctionsSet> stretched_by(
    std::uint32_t frames, const std::function<float(std::uint32_t)>& ratio) {
  return motion_of(2, frames, [&](std::uint32_t f, std::uint32_t p) {
    return p == 0 ? kLeft : kLeft + glm::vec3(ratio(f), 0.0f, 0.0f);
  });
}

TEST(Stretch, AOneFrameSpikeNeverFiresWithAWindowOfTwoFramesOrMore) {
  // at rest but for frame 3, stretched to twice the rest distance
  auto motion = stretched_by(8, [](std::uint32_t f) { return f == 3 ? 2.0f : 1.0f; });
  for (const int k : {2, 3}) {
    const Model model =
        two_quad_model("spike" + std::to_string(k),
                       R"({"type": "core.Stretch", "params": {"threshold": 1.5, "frames": )" +
                           std::to_string(k) + "}}",
                       8, motion);
    EXPECT_TRUE(firing_frames(model, "spike" + std::to_string(k)).empty()) << "k = " << k;
  }
  // a window of one frame is the instantaneous test: the spike fires
  const Model instant = two_quad_model(
      "spike1", R"({"type": "core.Stretch", "params": {"threshold": 1.5, "frames": 1}})", 8,
      motion);
  EXPECT_EQ(firing_frames(instant, "spike1"), (std::vector<long long>{3}));
}

TEST(Stretch, ASustainedStretchFiresOnceItHasLastedKFrames) {
  // stretched from frame 2 to the end, with a dip under the threshold at frame 5
  auto motion = stretched_by(10, [](std::uint32_t f) { return f >= 2 && f != 5 ? 1.8f : 1.0f; });
  const Model model = two_quad_model(
      "sustained", R"({"type": "core.Stretch", "params": {"threshold": 1.5, "frames": 3}})", 10,
      motion);
  // frames 2, 3, 4 make the first full window; the dip at 5 empties the windows ending at 5, 6
  // and 7; frames 6, 7, 8 fill one again
  EXPECT_EQ(firing_frames(model, "sustained"), (std::vector<long long>{4, 8, 9}));
}

/// A motion of four points, pairs (0, 1) and (2, 3) at rest distance 1; pair (0, 1) is stretched
/// to twice that in the frames `first_stretched`, pair (2, 3) in `second_stretched`.
std::shared_ptr<AnimationFunctionsSet> two_pairs(
    std::uint32_t frames, const std::function<bool(std::uint32_t)>& first_stretched,
    const std::function<bool(std::uint32_t)>& second_stretched) {
  return motion_of(4, frames, [&](std::uint32_t f, std::uint32_t p) {
    const float y = p < 2 ? 0.0f : 5.0f;
    const bool stretched = p < 2 ? first_stretched(f) : second_stretched(f);
    const float x = p % 2 == 0 ? 0.0f : (stretched ? 2.0f : 1.0f);
    return glm::vec3(x, y, 0.0f);
  });
}

Model point_pairs_model(const std::string& name, const std::string& mode, std::uint32_t frames,
                        std::shared_ptr<const MotionSource> motion,
                        const std::string& pairs = "[[0, 1], [2, 3]]") {
  const auto dir = temp_dir(name);
  std::ofstream(dir / "model.json") << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": )"
                                    << frames - 1 << R"(},
    "components": {
      "sense": {"type": "core.PointPairDistances",
                "params": {"pairs": )"
                                    << pairs << R"(, "mode": ")" << mode << R"(", "threshold": 1.5}}
    },
    "lines": {"modification": ["sense"]}
  })";
  Model model = load_model(dir / "model.json", core_packs());
  model.motion = std::move(motion);
  return model;
}

struct Firing {
  long long frame;
  PointPairs fired;
  std::int64_t reached;
};

std::vector<Firing> firings(const Model& model, const std::string& name) {
  Engine engine(model, RunOptions(temp_dir(name + "_run")));
  engine.initialise();
  std::vector<Firing> out;
  while (engine.step())
    out.push_back({engine.records().back().frame,
                   std::any_cast<const PointPairs&>(engine.outlet("sense", "fired").value),
                   std::any_cast<std::int64_t>(engine.outlet("sense", "reached").value)});
  return out;
}

TEST(PointPairDistances, ASequenceFiresInOrderWhereASetFiresEachPairOnItsOwn) {
  // the second pair stretches from frame 1, the first only from frame 3 to frame 4
  auto motion = two_pairs(
      7, [](std::uint32_t f) { return f == 3 || f == 4; }, [](std::uint32_t f) { return f >= 1; });
  const PointPair first{0, 1}, second{2, 3};
  const auto set = firings(point_pairs_model("set", "set", 7, motion), "set");
  const auto sequence = firings(point_pairs_model("sequence", "sequence", 7, motion), "sequence");
  ASSERT_EQ(set.size(), 7u);
  ASSERT_EQ(sequence.size(), 7u);
  for (std::size_t f = 0; f < 7; ++f) {
    PointPairs expected_set;
    if (f == 3 || f == 4) expected_set.push_back(first);
    if (f >= 1) expected_set.push_back(second);
    EXPECT_EQ(set[f].fired, expected_set) << "set, frame " << f;
    // the second pair waits for the first (frame 3), then fires whenever it is stretched
    PointPairs expected_sequence;
    if (f == 3 || f == 4) expected_sequence.push_back(first);
    if (f >= 3) expected_sequence.push_back(second);
    EXPECT_EQ(sequence[f].fired, expected_sequence) << "sequence, frame " << f;
    EXPECT_EQ(sequence[f].reached, f >= 3 ? 2 : 0) << "sequence, frame " << f;
    EXPECT_EQ(set[f].reached, f >= 3 ? 2 : f >= 1 ? 1 : 0) << "set, frame " << f;
  }
}

// The pairs are a list parameter: the model is refused where it says something else, before
// any frame, with the JSON pointer and what a list of pairs looks like.
TEST(PointPairDistances, PairsThatAreNotPairsAreRefusedWhenTheModelLoads) {
  auto motion = two_pairs(
      2, [](std::uint32_t) { return false; }, [](std::uint32_t) { return false; });
  for (const std::string& bad :
       {std::string("\"0-1 2-3\""), std::string("[[0, 1], [2]]"), std::string("[[0, -1]]")}) {
    try {
      point_pairs_model("malformed", "set", 2, motion, bad);
      FAIL() << "a model with pairs " << bad << " loaded";
    } catch (const ModelError& e) {
      EXPECT_THAT(e.what(), HasSubstr("/components/sense/params/pairs")) << e.what();
      EXPECT_THAT(e.what(), bad == "[[0, -1]]" ? HasSubstr("outside [0, +inf]")
                                               : HasSubstr("[[0, 1], [2, 3]]"))
          << e.what();
    }
  }
  try {
    point_pairs_model("bad_mode", "sequnce", 2, motion);
    FAIL() << "a model with mode 'sequnce' loaded";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/components/sense/params/mode"));
    EXPECT_THAT(e.what(), HasSubstr("'sequnce' is not one of set, sequence"));
  }
}

}  // namespace
}  // namespace morphomap::host
