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
//
// BM_FineTear runs examples/fine_tear's model (a P x P cloth simulated by physics.Simulate, held
// left, pulled right, torn through a weak band; no export) on an N x N map; one iteration is the
// whole run of 16 frames, initialisation untimed. Counters: ms_per_frame (the mean of frames 1..15,
// each engine step timed whole), first_frame_ms (frame 0 builds the animator's tables),
// max_tear_over_quiet (the slowest frame that tore over the median frame that did not),
// tear_frames, quiet_ms, max_tear_ms, update_ms (modification_update on tearing frames) and the
// lines and instances of the slowest tearing frame (slowest_tear_<line>_ms,
// slowest_tear_instance_<name>_ms; slowest_tear_engine_ms: the rest of its step, the census).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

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

/// examples/fine_tear/model.json without its export, for an n x n map and a side x side cloth.
std::string fine_tear_model(unsigned n, std::uint32_t side, const char* animator) {
  const double extent = 3.2;  // the example's: 32 masses 0.1 apart, 512 quads of 0.00625
  std::ostringstream m;
  m << R"({"morphomap": 1, "packs": ["core", "physics"], "inputs": {"scene": "scene.json"},
    "frames": {"first": 0, "last": 15, "rate": 24},
    "components": {
      "simulate": {"type": "physics.Simulate"},
      "grid": {"type": "core.QuadGrid", "params": {"width": )"
    << n << R"(, "height": )" << n << R"(, "cell_size": )" << extent / n << R"(}},
      "zones": {"type": "core.FloodZones", "params": {"overlap": 4}},
      "sense": {"type": "core.PairDistance", "params": {"threshold": 1.5}},
      "select": {"type": "core.ZoneBorder", "params": {"irregularity": 0.4, "scale": )"
    << extent / side << R"(, "seed": 11},
                 "inputs": {"pairs": "sense.pairs"}},
      "tear": {"type": "core.Unsew", "params": {"alpha": 2}, "inputs": {"cells": "select.cells"}},
      "regroup": {"type": "core.UpdateZones", "inputs": {"created": "tear.created"}},
      "animate": {"type": ")"
    << animator << R"("}},
    "lines": {"initial_geometry": ["simulate", "grid"], "initial_clustering": ["zones"],
              "modification": ["sense", "select", "tear"], "modification_update": ["regroup"],
              "animation": ["animate"]}})";
  return m.str();
}

std::string fine_tear_scene(std::uint32_t side) {
  std::ostringstream s;
  s << R"({"morphomap_scene": 1, "frames": 16, "frame_rate": 24, "substeps": 20,
    "gravity": [0, 0, 0], "builders": [{"type": "cloth", "name": "cloth", "columns": )"
    << side << R"(, "rows": )" << side << R"(, "spacing": )" << 3.2 / side
    << R"(, "mass": 0.01, "stiffness": 50, "shear_stiffness": 10, "damping": 0.005,
      "break_elongation": 1.0, "pin": ["left"], "pull": ["right"],
      "pull_velocity": [0.8, 0.0, 0.1],
      "frailty": {"axis": "x", "at": 0.5, "break_elongation": 0.006}}]})";
  return s.str();
}

/// Per frame of one run: its whole step in ms, whether it tore, its lines' ms.
struct FrameTimes {
  std::vector<double> ms, update_ms;
  std::vector<bool> tore;
  std::vector<std::vector<std::pair<std::string, double>>> lines;
};

FrameTimes run_once(const Model& model, const fs::path& dir) {
  Engine engine(model, RunOptions(dir));
  engine.initialise();
  FrameTimes t;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    if (!engine.step()) break;
    t.ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    const FrameRecord& r = engine.records().back();
    t.tore.push_back(r.events.unsews > 0);
    double update = 0.0;
    for (const auto& [line, ms] : r.line_ms)
      if (line == "modification_update") update = ms;
    t.update_ms.push_back(update);
    t.lines.push_back(r.line_ms);
    if (r.events.unsews > 0)  // and each instance of a tearing frame
      for (const auto& [name, stats] : engine.instance_stats())
        t.lines.back().emplace_back("instance_" + name, stats.ms_frame);
  }
  return t;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void BM_FineTear(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  const auto side = static_cast<std::uint32_t>(state.range(1));
  const char* animator = kAnimators[state.range(2)];
  const auto dir = test::temp_dir("fine_tear_bench_tear");
  std::ofstream(dir / "scene.json") << fine_tear_scene(side);
  const Model model = test::write_and_load(dir, fine_tear_model(n, side, animator));
  std::vector<double> later, quiet, tears, updates, first;
  std::vector<std::pair<std::string, double>> slowest;  // the lines of the slowest tearing frame
  for (auto _ : state) {
    const FrameTimes t = run_once(model, dir);
    double total = 0.0;
    for (std::size_t f = 0; f < t.ms.size(); ++f) {
      total += t.ms[f];
      if (f == 0) {
        first.push_back(t.ms[f]);
        continue;
      }
      later.push_back(t.ms[f]);
      (t.tore[f] ? tears : quiet).push_back(t.ms[f]);
      if (!t.tore[f]) continue;
      updates.push_back(t.update_ms[f]);
      if (t.ms[f] >= *std::max_element(tears.begin(), tears.end())) slowest = t.lines[f];
    }
    state.SetIterationTime(total / 1000.0);
  }
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  const double max_tear = tears.empty() ? 0.0 : *std::max_element(tears.begin(), tears.end());
  state.counters["ms_per_frame"] = mean(later);
  state.counters["first_frame_ms"] = mean(first);
  state.counters["quiet_ms"] = median(quiet);
  state.counters["max_tear_ms"] = max_tear;
  state.counters["max_tear_over_quiet"] = quiet.empty() ? 0.0 : max_tear / median(quiet);
  state.counters["tear_frames"] = static_cast<double>(tears.size()) / state.iterations();
  state.counters["update_ms"] = mean(updates);
  double lines = 0.0;
  for (const auto& [line, ms] : slowest) {
    state.counters["slowest_tear_" + line + "_ms"] = ms;
    if (line.rfind("instance_", 0) != 0) lines += ms;
  }
  // the rest of that frame: the engine's own work (the cell census of run.json)
  state.counters["slowest_tear_engine_ms"] = max_tear - lines;
  state.SetLabel(animator);
  fs::remove_all(dir);
}

void tear_arguments(benchmark::internal::Benchmark* b) {
  for (int a = 0; a < 3; ++a) {
    b->Args({64, 8, a});
    b->Args({512, 32, a});
    b->Args({2048, 64, a});
  }
}
BENCHMARK(BM_FineTear)->Apply(tear_arguments)->Unit(benchmark::kMillisecond)->UseManualTime();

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
