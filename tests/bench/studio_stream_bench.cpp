// What the studio adds to a frame (issue 25): a waving N x N quad cloth run by a StudioSession
// feeding one page, against the same frames by the engine alone. Time per iteration = one frame.
//
//   BM_StudioFrame/<N>   one tick(): the engine's step, the flat mesh's positions, the frame's
//                        binary message encoded and handed to the page (positions only)
//   BM_EngineFrame/<N>   the engine's step alone
//   BM_StudioTearFrame/<N>  a frame in which core.TearRow unsews N / 4 edges: the corner patch
//
// Counters: bytes a frame handed to the page. The studio's overhead is the difference of the two
// times; the end-to-end figure over a socket and in a browser is tests/browser/perf.test.mjs's.

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "studio/studio_session.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;

// A page that only counts what it is handed.
class CountingPage : public StudioOutput {
 public:
  void text(std::string) override {}
  void binary(std::shared_ptr<const std::string> bytes, FrameContent) override {
    ++frames;
    bytes_last = bytes->size();
  }
  long long frames = 0;
  std::size_t bytes_last = 0;
};

PackRegistry& packs() {
  static PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_BENCH_CORE_PACK_DIR);
    return r;
  }();
  return registry;
}

// The smoke model at N x N: a wave, and a tear along the middle row from frame `tear_from` on.
fs::path write_model(int n, long long tear_from, const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("morphomap_studio_bench_" + tag + std::to_string(n) + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double cell = 12.0 / n;
  std::ofstream(dir / "model.json")
      << R"({"morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 1000000},
    "components": {
      "grid": {"type": "core.QuadGrid", "params": {"width": )"
      << n << R"(, "height": )" << n << R"(, "cell_size": )" << cell << R"(}},
      "tear": {"type": "core.TearRow", "params": {"row": )"
      << n / 2 << R"(, "grid_width": )" << n << R"(, "start_frame": )" << tear_from
      << R"(, "edges_per_frame": )" << n / 4 << R"(}},
      "wave": {"type": "core.Wave", "params": {"split_y": )"
      << (n / 2 + 1) * cell << R"(}}},
    "lines": {"initial_geometry": ["grid"], "modification": ["tear"], "animation": ["wave"]}})";
  return dir;
}

void BM_StudioFrame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const fs::path dir = write_model(n, 1'000'000, "studio");
  CountingPage page;
  {
    StudioSession session(packs(), StudioOptions{dir / "model.json", dir / "out"});
    session.attach(page);
    session.handle(page, R"({"type": "step", "granularity": "frame"})");  // frame 0: the map
    while (session.tick()) {
    }
    session.handle(page, R"({"type": "run"})");
    for (auto _ : state) session.tick();  // one frame each
    state.counters["bytes_a_frame"] = static_cast<double>(page.bytes_last);
    session.detach(page);
  }
  fs::remove_all(dir);
}

void BM_EngineFrame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const fs::path dir = write_model(n, 1'000'000, "engine");
  {
    const Model model = load_model(dir / "model.json", packs());
    Engine engine(model, RunOptions(dir / "out"));
    engine.step();
    for (auto _ : state) engine.step();
  }
  fs::remove_all(dir);
}

// Tear frames: every iteration a fresh session torn from frame 1 on (the grid is built outside
// the timing); the tear runs 4 frames of n / 4 edges, the first timed.
void BM_StudioTearFrame(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const fs::path dir = write_model(n, 1, "tear");
  for (auto _ : state) {
    state.PauseTiming();
    CountingPage page;
    auto session =
        std::make_unique<StudioSession>(packs(), StudioOptions{dir / "model.json", dir / "out"});
    session->attach(page);
    session->handle(page, R"({"type": "step", "granularity": "frame"})");
    while (session->tick()) {
    }
    session->handle(page, R"({"type": "step", "granularity": "frame"})");
    state.ResumeTiming();
    while (session->tick()) {
    }
    state.PauseTiming();
    state.counters["bytes_a_frame"] = static_cast<double>(page.bytes_last);
    session->detach(page);
    session.reset();
    state.ResumeTiming();
  }
  fs::remove_all(dir);
}

BENCHMARK(BM_StudioFrame)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EngineFrame)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StudioTearFrame)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace morphomap::host::studio

BENCHMARK_MAIN();
