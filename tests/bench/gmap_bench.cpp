// MorphoMap's G-map kernel and CGAL 5.5's Generalized_map (as
// Linear_cell_complex_for_generalized_map, which carries the vertex positions) side by side on
// identical work. Rows come in pairs <Row>_MorphoMap / <Row>_CGAL; the argument is the grid size (n
// x n quads, n x n x n hexahedra). See README.md here for how to run it and for measured numbers.
//
// Both sides do the same thing with the same result, checked on every run (cell counts against
// closed formulas); a mismatch stops the row with an error rather than reporting a time.

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/Linear_cell_complex_for_generalized_map.h>
#include <CGAL/Linear_cell_complex_incremental_builder.h>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace {

using morphomap::Dart;
using morphomap::GMap;
using Lcc2 = CGAL::Linear_cell_complex_for_generalized_map<2, 3>;
using Lcc3 = CGAL::Linear_cell_complex_for_generalized_map<3, 3>;

// --- helpers -----------------------------------------------------------------------------------

/// Bytes currently allocated through malloc (all arenas plus mmapped chunks).
std::size_t heap_in_use() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

std::size_t quad_vertices(std::size_t n) {
  return (n + 1) * (n + 1);
}
std::size_t hex_vertices(std::size_t n) {
  return (n + 1) * (n + 1) * (n + 1);
}

void set_map_counters(benchmark::State& state, std::size_t darts, std::size_t cells) {
  state.counters["darts"] = static_cast<double>(darts);
  state.counters["cells"] = static_cast<double>(cells);
}

// The hand-timed parts (unsew_ms, sew_ms) count this thread's CPU time, like the rows themselves:
// on a shared machine wall time mostly measures how long the process waited for a core.
struct Clock {
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
double seconds_since(double start) {
  return Clock::now() - start;
}
/// unsew_ms: the part of an iteration spent in the unsews alone; sew_ms: the untimed sewing
/// back (ms per iteration).
void set_sew_counters(benchmark::State& state, double unsew_seconds, double sew_seconds) {
  if (unsew_seconds > 0)
    state.counters["unsew_ms"] =
        benchmark::Counter(unsew_seconds * 1e3, benchmark::Counter::kAvgIterations);
  state.counters["sew_ms"] =
      benchmark::Counter(sew_seconds * 1e3, benchmark::Counter::kAvgIterations);
}

/// Checks a whole map's cell counts (only on small grids: the smoke run proves the builders).
template <class Counts>
bool counts_are(benchmark::State& state, const Counts& got, const std::vector<std::size_t>& want) {
  for (std::size_t k = 0; k < want.size(); ++k)
    if (static_cast<std::size_t>(got[k]) != want[k]) {
      state.SkipWithError(("wrong number of " + std::to_string(k) + "-cells: " +
                           std::to_string(got[k]) + " instead of " + std::to_string(want[k]))
                              .c_str());
      return false;
    }
  return true;
}
std::vector<std::size_t> quad_grid_counts(std::size_t n) {
  return {quad_vertices(n), 2 * n * (n + 1), n * n, 1};
}
std::vector<std::size_t> hex_grid_counts(std::size_t n) {
  return {hex_vertices(n), 3 * n * (n + 1) * (n + 1), 3 * n * n * (n + 1), n * n * n, 1};
}
constexpr std::size_t kCheckAllCellsUpTo = 16;

// --- CGAL builders (the documented way: cells made one by one, then sewn) -----------------------

/// n x n quads. Vertex attributes are created once per grid point and shared by make_quadrangle,
/// so sew<2> never has to merge attributes: the fastest of the documented ways (see the
/// BuildGrid2Points / BuildGrid2Incremental variants below).
/// quads[y n + x] is make_quadrangle's dart: at corner (x, y), on the edge towards (x + 1, y).
void cgal_quad_grid(Lcc2& lcc, std::size_t n, std::vector<Lcc2::Dart_handle>& quads) {
  const std::size_t row = n + 1;
  std::vector<Lcc2::Vertex_attribute_handle> v(row * row);
  for (std::size_t j = 0; j < row; ++j)
    for (std::size_t i = 0; i < row; ++i)
      v[j * row + i] = lcc.create_vertex_attribute(
          Lcc2::Point(static_cast<double>(i), static_cast<double>(j), 0.0));
  quads.resize(n * n);
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x) {
      const std::size_t q = y * n + x;
      const auto d = lcc.make_quadrangle(v[y * row + x], v[y * row + x + 1],
                                         v[(y + 1) * row + x + 1], v[(y + 1) * row + x]);
      quads[q] = d;
      // left edge (at (x, y)) onto the right edge of the quad on the left (at its corner 1)
      if (x > 0) lcc.sew<2>(lcc.alpha<1>(d), lcc.alpha<0, 1>(quads[q - 1]));
      // bottom edge (at (x, y)) onto the top edge of the quad below (at its corner 3)
      if (y > 0) lcc.sew<2>(d, lcc.alpha<0, 1, 0, 1, 0>(quads[q - n]));
    }
}

/// The same with a point per make_quadrangle: sew<2> merges the vertex attributes.
void cgal_quad_grid_points(Lcc2& lcc, std::size_t n, std::vector<Lcc2::Dart_handle>& quads) {
  quads.resize(n * n);
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x) {
      const std::size_t q = y * n + x;
      const auto fx = static_cast<double>(x), fy = static_cast<double>(y);
      const auto d =
          lcc.make_quadrangle(Lcc2::Point(fx, fy, 0), Lcc2::Point(fx + 1, fy, 0),
                              Lcc2::Point(fx + 1, fy + 1, 0), Lcc2::Point(fx, fy + 1, 0));
      quads[q] = d;
      if (x > 0) lcc.sew<2>(lcc.alpha<1>(d), lcc.alpha<0, 1>(quads[q - 1]));
      if (y > 0) lcc.sew<2>(d, lcc.alpha<0, 1, 0, 1, 0>(quads[q - n]));
    }
}

/// The same through CGAL's incremental builder (faces by vertex indices, sews found by a map).
void cgal_quad_grid_incremental(Lcc2& lcc, std::size_t n) {
  CGAL::Linear_cell_complex_incremental_builder_3<Lcc2> builder(lcc);
  builder.begin_surface();
  const std::size_t row = n + 1;
  for (std::size_t j = 0; j < row; ++j)
    for (std::size_t i = 0; i < row; ++i)
      builder.add_vertex(Lcc2::Point(static_cast<double>(i), static_cast<double>(j), 0.0));
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x)
      builder.add_facet({y * row + x, y * row + x + 1, (y + 1) * row + x + 1, (y + 1) * row + x});
  builder.end_surface();
}

/// n x n x n hexahedra from make_hexahedron on shared vertex attributes, sewn by sew<3> to their
/// -x, -y and -z neighbours. hexes[(z n + y) n + x] is make_hexahedron's dart: on the -y face, at
/// corner (x, y, z), on the edge towards (x, y, z + 1).
void cgal_hex_grid(Lcc3& lcc, std::size_t n, std::vector<Lcc3::Dart_handle>& hexes) {
  const std::size_t row = n + 1;
  std::vector<Lcc3::Vertex_attribute_handle> v(row * row * row);
  for (std::size_t k = 0; k < row; ++k)
    for (std::size_t j = 0; j < row; ++j)
      for (std::size_t i = 0; i < row; ++i)
        v[(k * row + j) * row + i] = lcc.create_vertex_attribute(
            Lcc3::Point(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)));
  auto at = [&](std::size_t i, std::size_t j, std::size_t k) { return v[(k * row + j) * row + i]; };
  hexes.resize(n * n * n);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x) {
        const std::size_t h = (z * n + y) * n + x;
        // CGAL's order: p0 p1 p2 p3 one face, then p4 p5 p6 p7 above p3 p0 p1 p2
        const auto d = lcc.make_hexahedron(at(x, y, z), at(x + 1, y, z), at(x + 1, y + 1, z),
                                           at(x, y + 1, z), at(x, y + 1, z + 1), at(x, y, z + 1),
                                           at(x + 1, y, z + 1), at(x + 1, y + 1, z + 1));
        hexes[h] = d;
        // -x face onto the +x face of the left neighbour, both at (x, y, z) towards (x, y, z + 1)
        if (x > 0) lcc.sew<3>(lcc.alpha<2>(d), lcc.alpha<1, 0, 1, 2>(hexes[h - 1]));
        // -y face onto the +y face of the neighbour in front
        if (y > 0) lcc.sew<3>(d, lcc.alpha<2, 1, 0, 1, 2>(hexes[h - n]));
        // -z face onto the +z face of the neighbour below, at (x, y, z) towards (x + 1, y, z)
        if (z > 0) lcc.sew<3>(lcc.alpha<1, 2>(d), lcc.alpha<0, 1, 2>(hexes[h - n * n]));
      }
}

// --- shared fixtures: one map per size, kept between rows -------------------------------------

struct CgalGrid2 {
  Lcc2 lcc;
  std::vector<Lcc2::Dart_handle> quads;
};
struct CgalHex3 {
  Lcc3 lcc;
  std::vector<Lcc3::Dart_handle> hexes;
};

// Maps are cached by size so that rows of one size share one build (a CGAL 100^3 grid takes
// seconds to build); the rows that mutate a cached map restore it before they return.
template <class T>
using Cache = std::map<std::size_t, std::unique_ptr<T>>;

Cache<GMap> g_grid2, g_hex3;
Cache<CgalGrid2> g_cgal_grid2;
Cache<CgalHex3> g_cgal_hex3;

template <class T, class Build>
T& cached(Cache<T>& cache, std::size_t n, Build build) {
  auto& slot = cache[n];
  if (!slot) slot = build();
  return *slot;
}

GMap& morphomap_grid2(std::size_t n) {
  return cached(g_grid2, n, [&] {
    const auto u = static_cast<unsigned>(n);
    return std::make_unique<GMap>(morphomap::make_quad_grid(u, u));
  });
}
CgalGrid2& cgal_grid2(std::size_t n) {
  return cached(g_cgal_grid2, n, [&] {
    auto g = std::make_unique<CgalGrid2>();
    cgal_quad_grid(g->lcc, n, g->quads);
    return g;
  });
}
GMap& morphomap_hex3(std::size_t n) {
  return cached(g_hex3, n, [&] {
    const auto u = static_cast<unsigned>(n);
    return std::make_unique<GMap>(morphomap::make_hex_grid(u, u, u));
  });
}
CgalHex3& cgal_hex3(std::size_t n) {
  return cached(g_cgal_hex3, n, [&] {
    auto g = std::make_unique<CgalHex3>();
    cgal_hex_grid(g->lcc, n, g->hexes);
    return g;
  });
}
/// Frees cached maps, so that a row does not share the machine's memory with maps it does not use.
void drop_2_maps() {
  g_grid2.clear();
  g_cgal_grid2.clear();
}
void drop_3_maps() {
  g_hex3.clear();
  g_cgal_hex3.clear();
}

/// MorphoMap: the dart of quad (x, y) at corner (x, y) on the edge towards (x + 1, y), found by
/// its position (the builder gives quad (x, y) the darts [8 (y n + x), 8 (y n + x) + 8)).
Dart morphomap_bottom_dart(GMap& m, std::size_t n, std::size_t x, std::size_t y) {
  auto pos = m.attribute<glm::vec3>(morphomap::kVertex, morphomap::kPositionAttribute);
  const auto base = static_cast<Dart>(8 * (y * n + x));
  for (Dart d = base; d < base + 8; ++d) {
    const glm::vec3 p = pos[d], q = pos[m.alpha(0, d)];
    if (std::lround(p.x) == static_cast<long>(x) && std::lround(p.y) == static_cast<long>(y) &&
        std::lround(q.x) == static_cast<long>(x + 1) && std::lround(q.y) == static_cast<long>(y))
      return d;
  }
  return morphomap::kNoDart;
}

// --- BuildGrid2 ---------------------------------------------------------------------------------

void BuildGrid2_MorphoMap(benchmark::State& state) {
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  std::size_t darts = 0;
  for (auto _ : state) {
    auto m = std::make_unique<GMap>(
        morphomap::make_quad_grid(static_cast<unsigned>(n), static_cast<unsigned>(n)));
    state.PauseTiming();
    darts = m->dart_count();
    if (n <= kCheckAllCellsUpTo &&
        !counts_are(state, morphomap::cell_counts(*m), quad_grid_counts(n)))
      break;
    m.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, quad_vertices(n));
}

void BuildGrid2Serial_MorphoMap(benchmark::State& state) {
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  BuildGrid2_MorphoMap(state);
}

template <class Build>
void build_grid2_cgal(benchmark::State& state, Build build) {
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  std::size_t darts = 0;
  for (auto _ : state) {
    auto g = std::make_unique<CgalGrid2>();
    build(g->lcc, n, g->quads);
    state.PauseTiming();
    darts = g->lcc.number_of_darts();
    if (n <= kCheckAllCellsUpTo &&
        !counts_are(state, g->lcc.count_all_cells(), quad_grid_counts(n)))
      break;
    g.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, quad_vertices(n));
}

void BuildGrid2_CGAL(benchmark::State& state) {
  build_grid2_cgal(state, cgal_quad_grid);
}
void BuildGrid2Points_CGAL(benchmark::State& state) {
  build_grid2_cgal(state, cgal_quad_grid_points);
}
void BuildGrid2Incremental_CGAL(benchmark::State& state) {
  build_grid2_cgal(state, [](Lcc2& lcc, std::size_t n, std::vector<Lcc2::Dart_handle>&) {
    cgal_quad_grid_incremental(lcc, n);
  });
}

// --- CountVertices2 -----------------------------------------------------------------------------

void CountVertices2_MorphoMap(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  GMap& m = morphomap_grid2(n);
  std::size_t vertices = 0;
  for (auto _ : state) {
    vertices = morphomap::count_cells(m, morphomap::kVertex);
    benchmark::DoNotOptimize(vertices);
  }
  if (vertices != quad_vertices(n)) state.SkipWithError("wrong vertex count");
  set_map_counters(state, m.dart_count(), vertices);
}

void CountVertices2_CGAL(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Lcc2& lcc = cgal_grid2(n).lcc;
  std::size_t vertices = 0;
  for (auto _ : state) {
    vertices = 0;
    for (auto it = lcc.one_dart_per_cell<0>().begin(), end = lcc.one_dart_per_cell<0>().end();
         it != end; ++it)
      ++vertices;
    benchmark::DoNotOptimize(vertices);
  }
  if (vertices != quad_vertices(n)) state.SkipWithError("wrong vertex count");
  set_map_counters(state, lcc.number_of_darts(), vertices);
}

void CountVertices2CountCells_CGAL(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Lcc2& lcc = cgal_grid2(n).lcc;
  std::size_t vertices = 0;
  for (auto _ : state) {
    vertices = lcc.count_cells({0})[0];
    benchmark::DoNotOptimize(vertices);
  }
  if (vertices != quad_vertices(n)) state.SkipWithError("wrong vertex count");
  set_map_counters(state, lcc.number_of_darts(), vertices);
}

// --- Tear2: unsew alpha_2 along the line y = n / 2 (n edges), then count the vertices ------------
// Timed: the n unsews and the recount. Not timed: sewing the line back for the next iteration.

void Tear2_MorphoMap(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  GMap& m = morphomap_grid2(n);
  std::vector<std::pair<Dart, Dart>> line;
  for (std::size_t x = 0; x < n; ++x) {
    const Dart d = morphomap_bottom_dart(m, n, x, n / 2);
    if (d == morphomap::kNoDart) {
      state.SkipWithError("no dart on the line");
      return;
    }
    line.emplace_back(d, m.alpha(2, d));
  }
  std::size_t vertices = 0;
  double unsew_seconds = 0, sew_seconds = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    for (const auto& [d, e] : line) m.unsew(2, d);
    unsew_seconds += seconds_since(start);
    vertices = morphomap::count_cells(m, morphomap::kVertex);
    benchmark::DoNotOptimize(vertices);
    state.PauseTiming();
    const auto sewing = Clock::now();
    for (const auto& [d, e] : line) m.sew(2, d, e);
    sew_seconds += seconds_since(sewing);
    state.ResumeTiming();
  }
  if (vertices != quad_vertices(n) + n + 1)
    state.SkipWithError("wrong vertex count after the tear");
  if (n <= kCheckAllCellsUpTo && !m.is_valid())
    state.SkipWithError("invalid map after sewing back");
  set_map_counters(state, m.dart_count(), vertices);
  set_sew_counters(state, unsew_seconds, sew_seconds);
}

void Tear2_CGAL(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  CgalGrid2& g = cgal_grid2(n);
  Lcc2& lcc = g.lcc;
  std::vector<std::pair<Lcc2::Dart_handle, Lcc2::Dart_handle>> line;
  for (std::size_t x = 0; x < n; ++x) {
    const auto d = g.quads[(n / 2) * n + x];  // at (x, n/2) towards (x + 1, n/2)
    line.emplace_back(d, lcc.alpha<2>(d));
  }
  std::size_t vertices = 0;
  double unsew_seconds = 0, sew_seconds = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    for (const auto& de : line) lcc.unsew<2>(de.first);  // splits the vertex attributes
    unsew_seconds += seconds_since(start);
    vertices = 0;
    for (auto it = lcc.one_dart_per_cell<0>().begin(), end = lcc.one_dart_per_cell<0>().end();
         it != end; ++it)
      ++vertices;
    benchmark::DoNotOptimize(vertices);
    state.PauseTiming();
    const auto sewing = Clock::now();
    for (const auto& de : line) lcc.sew<2>(de.first, de.second);
    sew_seconds += seconds_since(sewing);
    state.ResumeTiming();
  }
  if (vertices != quad_vertices(n) + n + 1)
    state.SkipWithError("wrong vertex count after the tear");
  if (lcc.number_of_vertex_attributes() != quad_vertices(n))
    state.SkipWithError("vertex attributes not merged back");
  set_map_counters(state, lcc.number_of_darts(), vertices);
  set_sew_counters(state, unsew_seconds, sew_seconds);
}

// --- IsValid2
// -------------------------------------------------------------------------------------

void IsValid2_MorphoMap(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  GMap& m = morphomap_grid2(n);
  bool ok = false;
  for (auto _ : state) {
    ok = m.is_valid();
    benchmark::DoNotOptimize(ok);
  }
  if (!ok) state.SkipWithError("invalid");
  set_map_counters(state, m.dart_count(), quad_vertices(n));
}

void IsValid2_CGAL(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Lcc2& lcc = cgal_grid2(n).lcc;
  bool ok = false;
  for (auto _ : state) {
    ok = lcc.is_valid();
    benchmark::DoNotOptimize(ok);
  }
  if (!ok) state.SkipWithError("invalid");
  set_map_counters(state, lcc.number_of_darts(), quad_vertices(n));
}

// --- Memory2: bytes per dart of the n x n grid with its vertex positions -------------------------
// MorphoMap: GMap::memory_bytes() / dart_count() (heap_bytes_per_dart: the malloc growth, too).
// CGAL: growth of malloc's bytes in use (mallinfo2: uordblks + hblkhd) across the build, with
// the builder's own vector of handles freed before measuring; estimate_bytes_per_dart is CGAL's
// own Generalized_map::bytes().

void Memory2_MorphoMap(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  double per_dart = 0, heap_per_dart = 0, total = 0;
  std::size_t darts = 0;
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    auto m = std::make_unique<GMap>(
        morphomap::make_quad_grid(static_cast<unsigned>(n), static_cast<unsigned>(n)));
    const std::size_t after = heap_in_use();
    state.PauseTiming();
    darts = m->dart_count();
    per_dart = static_cast<double>(m->memory_bytes()) / static_cast<double>(darts);
    heap_per_dart = static_cast<double>(after - before) / static_cast<double>(darts);
    total = static_cast<double>(after - before);
    m.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, quad_vertices(n));
  state.counters["bytes_per_dart"] = per_dart;
  state.counters["heap_bytes_per_dart"] = heap_per_dart;
  state.counters["heap_MB"] = total / 1e6;
}

void Memory2_CGAL(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  double per_dart = 0, estimate = 0, total = 0;
  std::size_t darts = 0;
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    auto g = std::make_unique<CgalGrid2>();
    cgal_quad_grid(g->lcc, n, g->quads);
    state.PauseTiming();
    std::vector<Lcc2::Dart_handle>().swap(g->quads);
    const std::size_t after = heap_in_use();
    darts = g->lcc.number_of_darts();
    per_dart = static_cast<double>(after - before) / static_cast<double>(darts);
    estimate = static_cast<double>(g->lcc.bytes()) / static_cast<double>(darts);
    total = static_cast<double>(after - before);
    g.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, quad_vertices(n));
  state.counters["bytes_per_dart"] = per_dart;
  state.counters["estimate_bytes_per_dart"] = estimate;
  state.counters["heap_MB"] = total / 1e6;
  state.counters["sizeof_dart"] = static_cast<double>(sizeof(Lcc2::Dart));
}

// --- BuildHex3 ----------------------------------------------------------------------------------

void BuildHex3_MorphoMap(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto u = static_cast<unsigned>(n);
  std::size_t darts = 0;
  for (auto _ : state) {
    auto m = std::make_unique<GMap>(morphomap::make_hex_grid(u, u, u));
    state.PauseTiming();
    darts = m->dart_count();
    if (n <= kCheckAllCellsUpTo &&
        !counts_are(state, morphomap::cell_counts(*m), hex_grid_counts(n)))
      break;
    m.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, hex_vertices(n));
}

void BuildHex3Serial_MorphoMap(benchmark::State& state) {
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  BuildHex3_MorphoMap(state);
}

void BuildHex3_CGAL(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  std::size_t darts = 0;
  for (auto _ : state) {
    auto g = std::make_unique<CgalHex3>();
    cgal_hex_grid(g->lcc, n, g->hexes);
    state.PauseTiming();
    darts = g->lcc.number_of_darts();
    if (n <= kCheckAllCellsUpTo && !counts_are(state, g->lcc.count_all_cells(), hex_grid_counts(n)))
      break;
    g.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, hex_vertices(n));
}

// --- UnsewPlane3: unsew alpha_3 over the n x n faces of the plane z = n / 2
// ------------------------ Timed: the n^2 unsews. Not timed: sewing the plane back.

void UnsewPlane3_MorphoMap(benchmark::State& state) {
  drop_2_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  GMap& m = morphomap_hex3(n);
  // one dart per face: a dart of hexahedron (x, y, n/2) whose alpha_3 lies in (x, y, n/2 - 1)
  std::vector<std::pair<Dart, Dart>> plane;
  double sew_seconds = 0;
  const std::size_t z = n / 2;
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x) {
      const std::size_t h = (z * n + y) * n + x, below = h - n * n;
      for (auto d = static_cast<Dart>(48 * h); d < 48 * (h + 1); ++d)
        if (m.alpha(3, d) / 48 == below) {
          plane.emplace_back(d, m.alpha(3, d));
          break;
        }
    }
  if (plane.size() != n * n) {
    state.SkipWithError("plane not found");
    return;
  }
  for (auto _ : state) {
    for (const auto& [d, e] : plane) m.unsew(3, d);
    state.PauseTiming();
    const std::size_t pieces = n <= kCheckAllCellsUpTo ? morphomap::count_cells(m, 4) : 2;
    const auto sewing = Clock::now();
    for (const auto& [d, e] : plane) m.sew(3, d, e);
    sew_seconds += seconds_since(sewing);
    state.ResumeTiming();
    if (pieces != 2) {
      state.SkipWithError("the plane did not split the block");
      break;
    }
  }
  set_map_counters(state, m.dart_count(), n * n);
  state.counters["faces"] = static_cast<double>(n * n);
  set_sew_counters(state, 0, sew_seconds);
}

void UnsewPlane3_CGAL(benchmark::State& state) {
  drop_2_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  CgalHex3& g = cgal_hex3(n);
  Lcc3& lcc = g.lcc;
  std::vector<std::pair<Lcc3::Dart_handle, Lcc3::Dart_handle>> plane;
  double sew_seconds = 0;
  const std::size_t z = n / 2;
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x) {
      const auto d = lcc.alpha<1, 2>(g.hexes[(z * n + y) * n + x]);  // its -z face
      plane.emplace_back(d, lcc.alpha<3>(d));
    }
  for (auto _ : state) {
    for (const auto& de : plane) lcc.unsew<3>(de.first);
    state.PauseTiming();
    const std::size_t pieces = n <= kCheckAllCellsUpTo ? lcc.count_cells({4})[4] : 2;
    const auto sewing = Clock::now();
    for (const auto& de : plane) lcc.sew<3>(de.first, de.second);
    sew_seconds += seconds_since(sewing);
    state.ResumeTiming();
    if (pieces != 2) {
      state.SkipWithError("the plane did not split the block");
      break;
    }
  }
  set_map_counters(state, lcc.number_of_darts(), n * n);
  state.counters["faces"] = static_cast<double>(n * n);
  set_sew_counters(state, 0, sew_seconds);
}

// --- CountVertices3
// -------------------------------------------------------------------------------

void CountVertices3_MorphoMap(benchmark::State& state) {
  drop_2_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  GMap& m = morphomap_hex3(n);
  std::size_t vertices = 0;
  for (auto _ : state) {
    vertices = morphomap::count_cells(m, morphomap::kVertex);
    benchmark::DoNotOptimize(vertices);
  }
  if (vertices != hex_vertices(n)) state.SkipWithError("wrong vertex count");
  set_map_counters(state, m.dart_count(), vertices);
}

void CountVertices3_CGAL(benchmark::State& state) {
  drop_2_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  Lcc3& lcc = cgal_hex3(n).lcc;
  std::size_t vertices = 0;
  for (auto _ : state) {
    vertices = 0;
    for (auto it = lcc.one_dart_per_cell<0>().begin(), end = lcc.one_dart_per_cell<0>().end();
         it != end; ++it)
      ++vertices;
    benchmark::DoNotOptimize(vertices);
  }
  if (vertices != hex_vertices(n)) state.SkipWithError("wrong vertex count");
  set_map_counters(state, lcc.number_of_darts(), vertices);
}

// --- Memory3
// --------------------------------------------------------------------------------------

void Memory3_MorphoMap(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto u = static_cast<unsigned>(n);
  double per_dart = 0, heap_per_dart = 0, total = 0;
  std::size_t darts = 0;
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    auto m = std::make_unique<GMap>(morphomap::make_hex_grid(u, u, u));
    const std::size_t after = heap_in_use();
    state.PauseTiming();
    darts = m->dart_count();
    per_dart = static_cast<double>(m->memory_bytes()) / static_cast<double>(darts);
    heap_per_dart = static_cast<double>(after - before) / static_cast<double>(darts);
    total = static_cast<double>(after - before);
    m.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, hex_vertices(n));
  state.counters["bytes_per_dart"] = per_dart;
  state.counters["heap_bytes_per_dart"] = heap_per_dart;
  state.counters["heap_MB"] = total / 1e6;
}

void Memory3_CGAL(benchmark::State& state) {
  drop_2_maps();
  drop_3_maps();
  const auto n = static_cast<std::size_t>(state.range(0));
  double per_dart = 0, estimate = 0, total = 0;
  std::size_t darts = 0;
  for (auto _ : state) {
    const std::size_t before = heap_in_use();
    auto g = std::make_unique<CgalHex3>();
    cgal_hex_grid(g->lcc, n, g->hexes);
    state.PauseTiming();
    std::vector<Lcc3::Dart_handle>().swap(g->hexes);
    const std::size_t after = heap_in_use();
    darts = g->lcc.number_of_darts();
    per_dart = static_cast<double>(after - before) / static_cast<double>(darts);
    estimate = static_cast<double>(g->lcc.bytes()) / static_cast<double>(darts);
    total = static_cast<double>(after - before);
    g.reset();
    state.ResumeTiming();
  }
  set_map_counters(state, darts, hex_vertices(n));
  state.counters["bytes_per_dart"] = per_dart;
  state.counters["estimate_bytes_per_dart"] = estimate;
  state.counters["heap_MB"] = total / 1e6;
  state.counters["sizeof_dart"] = static_cast<double>(sizeof(Lcc3::Dart));
}

// --- registration
// ----------------------------------------------------------------------------------- Sizes: 16
// (2-maps) and 4 (3-maps) for the ctest smoke run; 1000 and 100 for the measurements.

constexpr int kSmoke2 = 16, kFull2 = 1000;
constexpr int kSmoke3 = 4, kFull3 = 100;

#define MORPHOMAP_GRID2(fn) BENCHMARK(fn)->Arg(kSmoke2)->Arg(kFull2)->Unit(benchmark::kMillisecond)
#define MORPHOMAP_HEX3(fn) BENCHMARK(fn)->Arg(kSmoke3)->Arg(kFull3)->Unit(benchmark::kMillisecond)

MORPHOMAP_GRID2(BuildGrid2_MorphoMap)->MeasureProcessCPUTime();  // TBB: CPU of all threads
MORPHOMAP_GRID2(BuildGrid2Serial_MorphoMap);
MORPHOMAP_GRID2(BuildGrid2_CGAL);
MORPHOMAP_GRID2(BuildGrid2Points_CGAL);
MORPHOMAP_GRID2(BuildGrid2Incremental_CGAL);
MORPHOMAP_GRID2(CountVertices2_MorphoMap);
MORPHOMAP_GRID2(CountVertices2_CGAL);
MORPHOMAP_GRID2(CountVertices2CountCells_CGAL);
MORPHOMAP_GRID2(Tear2_MorphoMap);
MORPHOMAP_GRID2(Tear2_CGAL);
MORPHOMAP_GRID2(IsValid2_MorphoMap);
MORPHOMAP_GRID2(IsValid2_CGAL);
MORPHOMAP_GRID2(Memory2_MorphoMap)->Iterations(1);
MORPHOMAP_GRID2(Memory2_CGAL)->Iterations(1);
MORPHOMAP_HEX3(BuildHex3_MorphoMap)->MeasureProcessCPUTime();
MORPHOMAP_HEX3(BuildHex3Serial_MorphoMap);
MORPHOMAP_HEX3(BuildHex3_CGAL);
MORPHOMAP_HEX3(UnsewPlane3_MorphoMap);
MORPHOMAP_HEX3(UnsewPlane3_CGAL);
MORPHOMAP_HEX3(CountVertices3_MorphoMap);
MORPHOMAP_HEX3(CountVertices3_CGAL);
MORPHOMAP_HEX3(Memory3_MorphoMap)->Iterations(1);
MORPHOMAP_HEX3(Memory3_CGAL)->Iterations(1);

// --- heap modes
// ----------------------------------------------------------------------------------- Page faults
// are part of building a big map, and on some machines (virtual machines above all) they cost far
// more than the work itself. Two modes make the runs reproducible:
//   --heap=cold (default): every large block is a fresh mmap, returned to the kernel when freed,
//     so every build pays for faulting its memory in, as the first build of a process does;
//   --heap=warm: malloc never uses mmap nor gives memory back, and --prefault_gb=G (default 6)
//     gigabytes are touched once up front, so builds run on memory the process already holds.

bool configure_heap(const std::string& mode, double prefault_gb) {
  if (mode == "cold") {
    // an explicit threshold also switches off glibc's adaptive threshold
    return mallopt(M_MMAP_THRESHOLD, 128 * 1024) == 1 && mallopt(M_TRIM_THRESHOLD, 128 * 1024) == 1;
  }
  if (mode != "warm") return false;
  if (mallopt(M_MMAP_MAX, 0) != 1 || mallopt(M_TRIM_THRESHOLD, -1) != 1) return false;
  const auto bytes = static_cast<std::size_t>(prefault_gb * 1e9);
  if (bytes > 0) {
    auto* block = static_cast<volatile char*>(std::malloc(bytes));
    if (!block) return false;
    for (std::size_t i = 0; i < bytes; i += 4096) block[i] = 0;
    std::free(const_cast<char*>(block));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string heap = "cold";
  double prefault_gb = 6;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--heap=", 0) == 0) {
      heap = arg.substr(7);
    } else if (arg.rfind("--prefault_gb=", 0) == 0) {
      prefault_gb = std::stod(arg.substr(14));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (!configure_heap(heap, prefault_gb)) {
    std::fprintf(stderr, "gmap_bench: cannot set up --heap=%s (cold or warm)\n", heap.c_str());
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("heap", heap);
  if (heap == "warm") benchmark::AddCustomContext("prefault_gb", std::to_string(prefault_gb));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
