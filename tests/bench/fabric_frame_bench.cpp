// fabric_frame_bench: the fabric tearing model per frame at 100 x 100, 316 x 316 and 1000 x 1000
// quads, through the real host, the real core pack and a real model file (FabricFrame_Model),
// beside the same frame written as one plain function (FabricFrame_Plain, fabric_frame_plain.hpp).
// One benchmark iteration is one frame; every frame tears about 1 % of the cloth's links
// (pull_motion.hpp). Counters give each line's milliseconds per frame, the frame's memory-traffic
// bound and the peak RSS. FabricFrame_PythonSensor: the model with its sensor written in Python
// (where the python pack is built). See README.md here.
#include <sys/resource.h>
#include <unistd.h>

#include <any>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "fabric_frame_plain.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/topology/traversal.hpp"
#include "pull_motion.hpp"

namespace morphomap::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr unsigned kFrames = 12;  // measured frames
// Untimed before them: the rest frame 0, then the first tearing frame, which numbers the edges
// and builds every per-cell cache once (reported apart, as first_tear_ms).
constexpr unsigned kWarmupFrames = 2;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// The single-thread streaming read rate of this machine now, in bytes per second: the best of a
/// few sums over a buffer far larger than the caches.
double streaming_read_rate() {
  static const double rate = [] {
    std::vector<double> buffer(std::size_t{32} << 20, 1.0);  // 256 MB
    double best = 0.0;
    for (int pass = 0; pass < 4; ++pass) {
      const auto start = Clock::now();
      double sum = std::accumulate(buffer.begin(), buffer.end(), 0.0);
      benchmark::DoNotOptimize(sum);
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      best = std::max(best, static_cast<double>(buffer.size() * sizeof(double)) / s);
    }
    return best;
  }();
  return rate;
}

/// Bytes a frame cannot avoid touching, whatever the implementation: two motion frames read by
/// the sensor and two by the animator (12 bytes a point each), every candidate pair (8 bytes),
/// the rest positions read and the positions written by the animator, and the positions copied
/// into the mesh (read and written), 12 bytes a vertex each.
double frame_bytes(std::size_t points, std::size_t candidate_pairs, std::size_t vertices) {
  return 4.0 * 12.0 * static_cast<double>(points) + 8.0 * static_cast<double>(candidate_pairs) +
         4.0 * 12.0 * static_cast<double>(vertices);
}

double max_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

struct Totals {
  LineTimes lines;
  double frame_ms = 0;
  double engine_ms = 0;  // the model's step outside its components: the engine's own work
  std::size_t torn = 0;
  void add(const LineTimes& t) {
    lines.sensing += t.sensing;
    lines.selection += t.selection;
    lines.modification += t.modification;
    lines.cluster_update += t.cluster_update;
    lines.animation += t.animation;
    lines.geometry += t.geometry;
  }
};

void report(benchmark::State& state, const PullPlan& plan, const Totals& totals, double initial_ms,
            double first_tear_ms, std::size_t candidates, std::size_t vertices) {
  const auto frames = static_cast<double>(state.iterations());
  const auto per_frame = [&](double total) { return benchmark::Counter(total / frames); };
  state.counters["ms_per_frame"] = per_frame(totals.frame_ms);
  state.counters["sensing_ms"] = per_frame(totals.lines.sensing);
  state.counters["selection_ms"] = per_frame(totals.lines.selection);
  state.counters["modification_ms"] = per_frame(totals.lines.modification);
  state.counters["cluster_update_ms"] = per_frame(totals.lines.cluster_update);
  state.counters["animation_ms"] = per_frame(totals.lines.animation);
  state.counters["geometry_ms"] = per_frame(totals.lines.geometry);
  state.counters["engine_ms"] = per_frame(totals.engine_ms);
  state.counters["initial_ms"] = initial_ms;
  state.counters["first_tear_ms"] = first_tear_ms;
  const double quads = static_cast<double>(plan.side) * plan.side;
  state.counters["ns_per_quad"] = totals.frame_ms / frames * 1e6 / quads;
  state.counters["torn_percent"] =
      100.0 * static_cast<double>(totals.torn) / frames / static_cast<double>(plan.links());
  const double rate = streaming_read_rate();
  const double bound_ms = frame_bytes(plan.side * plan.side, candidates, vertices) / rate * 1e3;
  state.counters["stream_GBps"] = rate / 1e9;
  state.counters["bound_ms"] = bound_ms;
  state.counters["bound_ratio"] = totals.frame_ms / frames / bound_ms;
  state.counters["max_rss_MB"] = max_rss_mb();
  if (totals.torn != plan.tears_per_frame() * static_cast<std::size_t>(state.iterations()))
    state.SkipWithError(("tore " + std::to_string(totals.torn) + " links, expected " +
                         std::to_string(plan.tears_per_frame()) + " a frame")
                            .c_str());
}

const host::PackRegistry& packs() {
  static const host::PackRegistry registry = [] {
    host::PackRegistry r;
    r.add_directory(MORPHOMAP_BENCH_CORE_PACK_DIR);
    r.add_directory(MORPHOMAP_BENCH_PACK_DIR);
    return r;
  }();
  return registry;
}

double outlet_seconds(const host::Engine& engine, const char* mark) {
  return std::any_cast<double>(engine.outlet(mark, "seconds").value);
}

void run_model(benchmark::State& state, const fs::path& model_file) {
  const auto side = static_cast<unsigned>(state.range(0));
  const PullPlan plan = PullPlan::for_side(side, kFrames + kWarmupFrames - 1);
  const auto motion = make_pull_motion(plan);
  const std::string size = std::to_string(side);
  host::Model model =
      host::load_model(model_file, packs(), {{"grid.width", size}, {"grid.height", size}});
  model.motion = motion;
  model.first_frame = 0;
  model.last_frame = kFrames + kWarmupFrames - 1;
  const fs::path out =
      fs::temp_directory_path() / ("morphomap_fabric_frame_bench_" + std::to_string(::getpid()));
  fs::create_directories(out);
  host::RunOptions options(out);
  // as the run command: outlets nothing reads are not computed, except those read here
  options.compute_unread_outlets = false;
  options.read_outlets = {"tear.created", "tear.unsewn", "cluster.neighbour_pairs",
                          "t0.seconds",   "t1.seconds",  "t2.seconds",
                          "t3.seconds",   "t4.seconds",  "t5.seconds"};
  host::Engine engine(model, options);
  const auto init_start = Clock::now();
  engine.initialise();
  const double initial_ms = ms_between(init_start, Clock::now());
  engine.step();  // frame 0, the rest frame: nothing tears
  const GMap& map = *engine.state().gmap;
  FlatMesh mesh;
  mesh.rebuild(map);
  const auto first_tear_start = Clock::now();
  engine.step();
  mesh.update(map);
  const double first_tear_ms = ms_between(first_tear_start, Clock::now());

  Totals totals;
  for (auto _ : state) {
    const auto start = Clock::now();
    engine.step();
    const auto geometry_start = Clock::now();
    mesh.update(map);
    benchmark::DoNotOptimize(mesh.positions().data());
    const auto end = Clock::now();
    totals.frame_ms += ms_between(start, end);
    LineTimes t;
    const double t0 = outlet_seconds(engine, "t0"), t1 = outlet_seconds(engine, "t1"),
                 t2 = outlet_seconds(engine, "t2"), t3 = outlet_seconds(engine, "t3"),
                 t4 = outlet_seconds(engine, "t4"), t5 = outlet_seconds(engine, "t5");
    t.sensing = (t1 - t0) * 1e3;
    t.selection = (t2 - t1) * 1e3;
    t.modification = (t3 - t2) * 1e3;
    t.cluster_update = (t4 - t3) * 1e3;
    t.animation = (t5 - t4) * 1e3;
    t.geometry = ms_between(geometry_start, end);
    totals.engine_ms += ms_between(start, geometry_start) - (t5 - t0) * 1e3;
    totals.add(t);
    totals.torn += std::any_cast<const Darts&>(engine.outlet("tear", "unsewn").value).size();
  }
  const auto& candidates =
      std::any_cast<const PointPairs&>(engine.outlet("cluster", "neighbour_pairs").value);
  report(state, plan, totals, initial_ms, first_tear_ms, candidates.size(),
         mesh.positions().size());
  fs::remove_all(out);
}

void FabricFrame_Model(benchmark::State& state) {
  run_model(state, MORPHOMAP_BENCH_MODEL);
}

#ifdef MORPHOMAP_BENCH_PYTHON
/// The benchmark's model with its sensor written in Python (python.PairDistance, the python
/// pack's twin of core.PairDistance): sensing_ms against FabricFrame_Model's is what one Python
/// call a frame, with NumPy doing the per-pair work, costs.
void FabricFrame_PythonSensor(benchmark::State& state) {
  nlohmann::json model = nlohmann::json::parse(std::ifstream(MORPHOMAP_BENCH_MODEL));
  model["packs"].push_back("python");
  model["components"]["sense"]["type"] = "python.PairDistance";
  const fs::path file = fs::temp_directory_path() /
                        ("morphomap_fabric_frame_python_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << model.dump(2);
  run_model(state, file);
  fs::remove(file);
}
#endif

void FabricFrame_Plain(benchmark::State& state) {
  const auto side = static_cast<unsigned>(state.range(0));
  const PullPlan plan = PullPlan::for_side(side, kFrames + kWarmupFrames - 1);
  const auto motion = make_pull_motion(plan);
  const auto init_start = Clock::now();
  PlainFabric fabric(side, motion);
  const double initial_ms = ms_between(init_start, Clock::now());
  const std::size_t candidates = plan.links();
  fabric.frame(0);  // the rest frame, as for the model
  const auto first_tear_start = Clock::now();
  fabric.frame(1);
  const double first_tear_ms = ms_between(first_tear_start, Clock::now());
  Totals totals;
  std::uint32_t f = kWarmupFrames;
  for (auto _ : state) {
    const auto start = Clock::now();
    const LineTimes t = fabric.frame(f++);
    benchmark::DoNotOptimize(fabric.mesh().positions().data());
    totals.frame_ms += ms_between(start, Clock::now());
    totals.add(t);
    totals.torn += fabric.unsewn_last_frame();
  }
  report(state, plan, totals, initial_ms, first_tear_ms, candidates,
         fabric.mesh().positions().size());
}

// One iteration per frame of the pull; the engine's frame clock advances with them. Model and
// Plain rows share their sizes and settings, so that they pair up in the output.
void fabric_rows(benchmark::internal::Benchmark* rows) {
  rows->Arg(100)->Arg(316)->Arg(1000)->Iterations(kFrames)->Unit(benchmark::kMillisecond);
  rows->UseRealTime();
}
BENCHMARK(FabricFrame_Model)->Apply(fabric_rows);
BENCHMARK(FabricFrame_Plain)->Apply(fabric_rows);
#ifdef MORPHOMAP_BENCH_PYTHON
BENCHMARK(FabricFrame_PythonSensor)
    ->Arg(100)
    ->Arg(316)
    ->Iterations(kFrames)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#endif

}  // namespace
}  // namespace morphomap::bench

BENCHMARK_MAIN();
