// The mass-interaction simulator stepping a cloth: n x n masses, structural and shear links
// (2 n (n - 1) + 2 (n - 1)^2 links: about 1,000,000 at n = 500). The counter steps_per_second is
// what the issue asks about (goal: >= 20 at 1M links on the 2-core reference machine); links/s is
// the same figure per link. Run: simulator_bench --benchmark_filter=/500/ (Release build).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "morphomap/motion/mass_interaction.hpp"
#include "morphomap/motion/scene_builders.hpp"

namespace {

using namespace morphomap;

MassInteractionScene cloth_scene(std::uint32_t n, bool breakable) {
  MassInteractionScene scene;
  ClothGridOptions cloth;
  cloth.columns = n;
  cloth.rows = n;
  cloth.spacing = 1.0 / n;
  // omega = sqrt(2 k / m) = 100 /s, omega dt = 0.2: stable at any size.
  cloth.mass = 0.01;
  cloth.stiffness = 50.0;
  cloth.shear_stiffness = 10.0;
  cloth.damping = 0.001;
  cloth.pin = ClothPin::top_corners;
  if (breakable) cloth.break_elongation = 0.5 / n;
  add_cloth_grid(scene, cloth);
  scene.substeps = 20;
  return scene;
}

void BM_ClothStep(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  const auto scene = cloth_scene(n, state.range(1) != 0);
  MassInteractionSimulator sim(scene);
  for (auto _ : state) {
    sim.step();
    benchmark::ClobberMemory();
  }
  for (const auto& x : sim.positions())
    if (!std::isfinite(x.y)) {
      state.SkipWithError("the cloth blew up (non-finite position)");
      break;
    }
  state.counters["links"] = static_cast<double>(scene.links.size());
  state.counters["masses"] = scene.mass_count();
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["links_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * scene.links.size(), benchmark::Counter::kIsRate);
}
// Args: masses per side, breakable (every link cohesive). 500: 997,002 links.
BENCHMARK(BM_ClothStep)
    ->ArgsProduct({{16, 100, 500}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
