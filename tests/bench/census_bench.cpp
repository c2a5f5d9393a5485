// The engine's cell census (topology/census.hpp) on the frame where a tear separates a quad grid:
// the grid cut along one column, then counted. Rows: `Census_Cut/<n>/<column>`, the census
// carrying its components through the cut (what a tearing frame pays), and
// `Census_FromScratch/<n>`, the same map counted and named anew. Column n/2 cuts the cloth in
// halves (the fine_tear example's tear); a small column tears a strip off. The counts are checked
// against the cut's closed form (two pieces) on every iteration.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "morphomap/topology/census.hpp"
#include "morphomap/topology/grid_builders.hpp"

namespace {

using morphomap::Dart;
using morphomap::GMap;

GMap numbered_grid(unsigned n) {
  GMap m = morphomap::make_quad_grid(n, n);
  for (unsigned dim = 0; dim <= 2; ++dim) m.enable_cell_ids(dim);
  return m;
}

// Unsews every alpha_2 link between quads (column - 1, y) and (column, y): the grid falls in two.
// Returns the links, to sew them back.
std::vector<std::pair<Dart, Dart>> cut_column(GMap& m, unsigned n, unsigned column) {
  std::vector<std::pair<Dart, Dart>> cut;
  for (unsigned y = 0; y < n; ++y) {
    const Dart first = 8 * (y * n + column - 1);
    for (Dart d = first; d < first + 8; ++d) {
      const Dart e = m.alpha(2, d);
      if (e != d && e / 8 == y * n + column) {
        m.unsew(2, d);
        cut.emplace_back(d, e);
        break;
      }
    }
  }
  return cut;
}

bool two_pieces(benchmark::State& state, const std::vector<std::size_t>& counts) {
  if (counts.back() == 2) return true;
  state.SkipWithError("the cut grid did not count two components");
  return false;
}

// One map and one census for the whole row, as the engine keeps them over frames: each
// iteration cuts (untimed), counts (timed), sews back and counts anew (untimed).
void BM_Census_Cut(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  const auto column = static_cast<unsigned>(state.range(1));
  GMap m = numbered_grid(n);
  morphomap::CellCensus census;
  census.count(m);
  std::size_t carried = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto cut = cut_column(m, n, column);
    state.ResumeTiming();
    const auto& counts = census.count(m);
    state.PauseTiming();
    carried += census.components_carried();
    if (!two_pieces(state, counts)) break;
    for (const auto& [a, b] : cut) m.sew(2, a, b);
    census.count(m);
    state.ResumeTiming();
  }
  state.counters["faces"] = static_cast<double>(n) * n;
  // 1 when the census carried its components through the cut, 0 when it counted them anew
  state.counters["carried"] =
      benchmark::Counter(static_cast<double>(carried), benchmark::Counter::kAvgIterations);
}

void BM_Census_FromScratch(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  GMap m = numbered_grid(n);
  cut_column(m, n, n / 2);
  morphomap::CellCensus census;
  for (auto _ : state) {
    census.forget();
    if (!two_pieces(state, census.count(m))) break;
  }
  state.counters["faces"] = static_cast<double>(n) * n;
}

BENCHMARK(BM_Census_Cut)
    ->Args({64, 32})
    ->Args({512, 256})
    ->Args({512, 2})
    ->Args({2048, 1024})
    ->Args({2048, 8})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Census_FromScratch)->Arg(64)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
