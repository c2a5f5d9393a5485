// A coarse motion driving a fine quad map (issue 11), per frame, through the real engine and the
// core pack: core.FloodZones once, then every frame core.PairDistance, core.ZoneBorder (with
// irregularity), core.Unsew, core.UpdateZones and one zone animator. The motion is a travelling
// wave of P x P points over an N x N map (N / P quads a side per point), below the tearing
// threshold, so a frame is the steady cost: sensing, selection and the animator's blend, plus
// the engine's own bookkeeping per frame (cell counts for run.json). The counters animation_ms
// and modification_ms are the engine's own timings of those two lines.
//
//   BM_FineFrame/<N>/<P>/<animator>   animator 0: WeightedClusterAverage, 1: InverseDistance,
//                                     2: ClusterRbf; time per iteration = one frame

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "core_components_support.hpp"  // tests/integration: writing and loading a model
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAnimators[] = {"core.WeightedClusterAverage", "core.InverseDistance",
                                      "core.ClusterRbf"};
constexpr std::uint32_t kFrames = 400;

std::shared_ptr<AnimationFunctionsSet> wave(std::uint32_t side, double spacing) {
  MotionInfo info;
  info.points = side * side;
  info.frames = kFrames;
  auto afs = std::make_shared<AnimationFunctionsSet>(info);
  const double extent = side * spacing;
  for (std::uint32_t f = 0; f < kFrames; ++f)
    for (std::uint32_t y = 0; y < side; ++y)
      for (std::uint32_t x = 0; x < side; ++x) {
        const double px = (x + 0.5) * spacing, py = (y + 0.5) * spacing;
        const double z = 0.05 * extent * std::sin(6.0 * px / extent - 0.2 * f) *
                         std::cos(4.0 * py / extent + 0.1 * f);
        afs->set_point(f, y * side + x, glm::vec3(px, py, z));
      }
  return afs;
}

void BM_FineFrame(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  const auto side = static_cast<std::uint32_t>(state.range(1));
  const char* animator = kAnimators[state.range(2)];
  const auto dir = test::temp_dir("fine_tear_bench");
  const double cell = 1.0 / n;
  std::ostringstream model_json;
  model_json << R"({
    "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": )"
             << kFrames - 1 << R"(},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": )"
             << n << R"(, "height": )" << n << R"(, "cell_size": )" << cell << R"(}},
      "zones": {"type": "core.FloodZones", "params": {"overlap": 4}},
      "sense": {"type": "core.PairDistance", "params": {"threshold": 1e9}},
      "select": {"type": "core.ZoneBorder", "params": {"irregularity": 0.25},
                 "inputs": {"pairs": "sense.pairs"}},
      "tear": {"type": "core.Unsew", "params": {"alpha": 2}, "inputs": {"cells": "select.cells"}},
      "regroup": {"type": "core.UpdateZones", "inputs": {"created": "tear.created"}},
      "animate": {"type": ")"
             << animator << R"("}
    },
    "lines": {"initial_geometry": ["grid"], "initial_clustering": ["zones"],
              "modification": ["sense", "select", "tear"], "modification_update": ["regroup"],
              "animation": ["animate"]}
  })";
  Model model = test::write_and_load(dir, model_json.str());
  model.motion = wave(side, 1.0 / side);
  auto engine = std::make_unique<Engine>(model, RunOptions(dir));
  const auto start = [&] {
    engine = std::make_unique<Engine>(model, RunOptions(dir));
    engine->initialise();
    engine->step();  // the first frame builds the animator's tables
  };
  start();
  double animation_ms = 0.0, modification_ms = 0.0;
  for (auto _ : state) {
    if (!engine->step()) {  // out of frames: start again, untimed
      state.PauseTiming();
      start();
      state.ResumeTiming();
      engine->step();
    }
    for (const auto& [line, ms] : engine->records().back().line_ms) {
      if (line == "animation") animation_ms += ms;
      if (line == "modification") modification_ms += ms;
    }
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["animation_ms"] = animation_ms / frames;
  state.counters["modification_ms"] = modification_ms / frames;
  state.counters["quads"] = static_cast<double>(n) * n;
  state.counters["points"] = static_cast<double>(side) * side;
  state.SetLabel(animator);
  fs::remove_all(dir);
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int a = 0; a < 3; ++a) {
    b->Args({64, 4, a});
    b->Args({512, 32, a});
    b->Args({2048, 64, a});
  }
}
BENCHMARK(BM_FineFrame)->Apply(arguments)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace morphomap::host

BENCHMARK_MAIN();
