// The parallel cell census (topology/census.hpp) against an independent union-find reference
// (topology_test_support.hpp) and the kernel's traversal, on seeded random maps of every small
// dimension, with and without cell ids, and on grids large enough to be split between threads.

#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <random>

#include "morphomap/topology/census.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "topology_test_support.hpp"

namespace morphomap {
namespace {

using test::insert_template;
using test::polygon_template;

// Polygons of random sizes glued by random sews, some cut again, some removed: deleted darts,
// free darts and cells of every shape the kernel allows.
GMap random_map(unsigned n, unsigned seed) {
  std::mt19937 rng(seed);
  GMap m(n);
  const int polygons = 6 + static_cast<int>(rng() % 10);
  for (int p = 0; p < polygons; ++p)
    insert_template(m, polygon_template(n, 1 + rng() % 5, n > 1 || rng() % 2));
  auto random_dart = [&] { return static_cast<Dart>(rng() % m.capacity()); };
  for (int step = 0; step < 200; ++step) {
    const unsigned i = rng() % (n + 1);
    const Dart d = random_dart(), e = random_dart();
    if (!m.is_alive(d) || !m.is_alive(e)) continue;
    if (rng() % 4 == 0) {
      if (!m.is_free(i, d)) m.unsew(i, d);
    } else if (m.is_free(i, d) && m.is_free(i, e)) {
      m.try_sew(i, d, e);
    }
  }
  for (int r = 0; r < 2; ++r) {
    const Dart d = random_dart();
    if (m.is_alive(d)) m.remove_top_cell(d);
  }
  return m;
}

std::size_t reference_orbits(const GMap& m, OrbitMask mask) {
  const auto model = test::read_alphas(m);
  return test::count_labels(model, test::orbit_labels(model, mask));
}

void expect_every_mask_counted(const GMap& m, const std::string& what) {
  std::vector<std::uint32_t> scratch;
  for (OrbitMask mask = 0; mask <= all_alphas(m.dimension()); ++mask)
    EXPECT_EQ(parallel_count_orbits(m, mask, scratch), reference_orbits(m, mask))
        << what << ", mask " << mask;
  EXPECT_EQ(parallel_cell_counts(m, scratch), cell_counts(m)) << what;
}

TEST(ParallelCensus, CountsEveryOrbitOfRandomMapsLikeTheReference) {
  for (unsigned n = 1; n <= 3; ++n)
    for (unsigned seed = 1; seed <= 12; ++seed) {
      GMap m = random_map(n, seed);
      ASSERT_TRUE(m.is_valid()) << m.validate().message;
      ASSERT_LT(m.dart_count(), m.capacity()) << "the removals should leave deleted darts";
      const std::string what = std::to_string(n) + "-map seed " + std::to_string(seed);
      expect_every_mask_counted(m, what + ", ids as built");
      // numbered dimensions change the path taken (ids, union-find over cells): count again
      for (unsigned dim = 0; dim <= n; ++dim)
        if (seed % (dim + 2) == 0) m.enable_cell_ids(dim);
      expect_every_mask_counted(m, what + ", more ids");
    }
}

TEST(ParallelCensus, SplitGridsCountAlikeOnOneAndTwoThreads) {
  std::mt19937 rng(7);
  GMap grid = make_quad_grid(300, 240);  // 576,000 darts: many chunks
  // every other link cut: faces alone and in clumps
  for (Dart d = 0; d < grid.capacity(); ++d)
    if (!grid.is_free(2, d) && rng() % 2) grid.unsew(2, d);
  GMap cube = make_hex_grid(30, 30, 20);
  for (Dart d = 0; d < cube.capacity(); ++d)
    if (!cube.is_free(3, d) && rng() % 2) cube.unsew(3, d);
  for (const GMap* m : {&grid, &cube}) {
    const auto want = cell_counts(*m);
    ASSERT_GT(want.back(), 1u) << "the cuts should have split the map";
    std::vector<std::uint32_t> scratch;
    for (const int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      EXPECT_EQ(parallel_cell_counts(*m, scratch), want) << threads << " threads";
      EXPECT_EQ(parallel_count_orbits(*m, all_alphas(m->dimension()), scratch),
                reference_orbits(*m, all_alphas(m->dimension())));
    }
  }
}

TEST(CellCensus, ReusesItsCountsOnlyWhileTheMapIsUnchanged) {
  GMap m = make_quad_grid(20, 10);
  CellCensus census;
  EXPECT_EQ(census.count(m), cell_counts(m));
  EXPECT_FALSE(census.reused());
  EXPECT_EQ(census.count(m), cell_counts(m));
  EXPECT_TRUE(census.reused());
  // each unsew(2) of an inner edge splits that edge in two
  const auto before = census.count(m);
  int unsewn = 0;
  for (Dart d = 0; d < m.capacity() && unsewn < 5; d += 37)
    if (!m.is_free(2, d)) {
      m.unsew(2, d);
      ++unsewn;
    }
  ASSERT_EQ(unsewn, 5);
  const auto cut = census.count(m);
  EXPECT_FALSE(census.reused());
  EXPECT_EQ(cut, cell_counts(m));
  EXPECT_EQ(cut[kEdge], before[kEdge] + 5);
  census.count(m);
  census.forget();
  census.count(m);
  EXPECT_FALSE(census.reused());
  // another map with the same darts and events: its own storage, so counted anew
  GMap other = make_quad_grid(10, 20);
  GMap uncut = make_quad_grid(20, 10);
  EXPECT_EQ(census.count(uncut), cell_counts(uncut));
  EXPECT_FALSE(census.reused());
  EXPECT_EQ(census.count(other).back(), 1u);
  EXPECT_FALSE(census.reused());
}

// The darts of the vertical line x = column of a grid with unit cells that alpha_2 sews: cutting
// them all separates the grid into two pieces.
std::vector<Dart> column_line(GMap& m, unsigned column) {
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::vector<Dart> line;
  for (Dart d = 0; d < m.capacity(); ++d)
    if (m.is_alive(d) && !m.is_free(2, d) && position[d].x == static_cast<float>(column) &&
        position[m.alpha(0, d)].x == static_cast<float>(column))
      line.push_back(d);
  return line;
}

// Frames that tear: whole columns cut in random order within a frame (strips fall off, the big
// piece stays), random tears that isolate single quads, then sews back. After every frame the
// census equals the traversal's counts; on frames that only unsew it carried the components over.
TEST(CellCensus, CarriesComponentsThroughFramesThatTear) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    GMap m = make_quad_grid(24, 16);
    m.enable_cell_ids(kEdge);
    m.enable_cell_ids(kFace);
    CellCensus census;
    ASSERT_EQ(census.count(m), cell_counts(m));
    std::vector<std::pair<Dart, Dart>> torn;
    const auto tear = [&](Dart d) {
      if (m.is_free(2, d)) return;
      torn.emplace_back(d, m.alpha(2, d));
      m.unsew(2, d);
    };
    for (unsigned frame = 0; frame < 8; ++frame) {
      std::vector<Dart> cut;
      for (unsigned column = 3 + 2 * frame; column < 5 + 2 * frame; ++column)
        for (const Dart d : column_line(m, column)) cut.push_back(d);
      std::shuffle(cut.begin(), cut.end(), rng);
      for (const Dart d : cut) tear(d);
      for (int k = 0; k < 30; ++k) tear(static_cast<Dart>(rng() % m.capacity()));
      ASSERT_EQ(census.count(m), cell_counts(m)) << "seed " << seed << ", frame " << frame;
      EXPECT_TRUE(census.components_carried()) << "seed " << seed << ", frame " << frame;
    }
    EXPECT_GT(census.count(m).back(), 8u);  // the strips, at least
    // sews join pieces again: counted anew, still right
    std::shuffle(torn.begin(), torn.end(), rng);
    for (std::size_t k = 0; k < torn.size() / 2; ++k) {
      const auto [a, b] = torn[k];
      if (m.is_free(2, a) && m.is_free(2, b) && !m.why_not_sewable(2, a, b)) m.sew(2, a, b);
    }
    EXPECT_EQ(census.count(m), cell_counts(m));
    EXPECT_FALSE(census.components_carried());
    // and tearing again afterwards is carried again
    for (int k = 0; k < 40; ++k) tear(static_cast<Dart>(rng() % m.capacity()));
    EXPECT_EQ(census.count(m), cell_counts(m));
    EXPECT_TRUE(census.components_carried());
  }
}

// A tear that cuts a map in halves is not explored to its end (each half is far more than the
// census's budget): it counts anew, with the same numbers, and the next frame's small strip torn
// off is carried again.
TEST(CellCensus, CountsAnewWhenATearCutsTheMapInHalves) {
  GMap m = make_quad_grid(128, 128);
  m.enable_cell_ids(kEdge);
  m.enable_cell_ids(kFace);
  CellCensus census;
  ASSERT_EQ(census.count(m), cell_counts(m));
  const auto cut = [&](unsigned column) {
    for (const Dart d : column_line(m, column))
      if (!m.is_free(2, d)) m.unsew(2, d);
  };
  cut(64);
  EXPECT_EQ(census.count(m), cell_counts(m));
  EXPECT_EQ(census.count(m).back(), 2u);
  EXPECT_FALSE(census.components_carried());
  cut(2);
  EXPECT_EQ(census.count(m), cell_counts(m));
  EXPECT_EQ(census.count(m).back(), 3u);
  EXPECT_TRUE(census.components_carried());
}

// A long tear that separates nothing (500 of a row's 512 links, the row's ends left whole) has a
// thousand ends, whose two sides meet around the cut's end: carried, however many ends there are.
TEST(CellCensus, CarriesALongTearThatSeparatesNothing) {
  const unsigned width = 512, height = 16;
  GMap m = make_quad_grid(width, height);
  m.enable_cell_ids(kEdge);
  m.enable_cell_ids(kFace);
  CellCensus census;
  ASSERT_EQ(census.count(m).back(), 1u);
  for (unsigned x = 0; x < 500; ++x) {
    const Dart first = 8 * (7 * width + x);  // quad (x, 7), sewn to quad (x, 8) above
    for (Dart d = first; d < first + 8; ++d)
      if (const Dart e = m.alpha(2, d); e != d && e / 8 == 8 * width + x) {
        m.unsew(2, d);
        break;
      }
  }
  EXPECT_EQ(census.count(m), cell_counts(m));
  EXPECT_EQ(census.count(m).back(), 1u);
  EXPECT_TRUE(census.components_carried());
}

// Many pieces at once: random tears on small grids isolate single cells and small islands in the
// same frame, in 2D (faces, alpha_2) and in 3D (volumes, alpha_3); every frame is checked.
TEST(CellCensus, CarriesComponentsWhenManyPiecesFallOffAtOnce) {
  for (const unsigned seed : {11u, 12u, 13u, 14u, 15u, 16u}) {
    std::mt19937 rng(seed);
    const bool volume = seed % 2 == 0;
    GMap m = volume ? make_hex_grid(5, 4, 3) : make_quad_grid(12, 12);
    const unsigned n = m.dimension();
    for (unsigned dim = 0; dim <= n; ++dim) m.enable_cell_ids(dim);
    CellCensus census;
    ASSERT_EQ(census.count(m), cell_counts(m));
    for (unsigned frame = 0; frame < 10; ++frame) {
      for (int k = 0; k < 40; ++k) {
        const auto d = static_cast<Dart>(rng() % m.capacity());
        if (!m.is_free(n, d)) m.unsew(n, d);
      }
      ASSERT_EQ(census.count(m), cell_counts(m)) << "seed " << seed << ", frame " << frame;
      EXPECT_TRUE(census.components_carried()) << "seed " << seed << ", frame " << frame;
    }
    EXPECT_GT(census.count(m).back(), 10u);
  }
}

// No numbered cells: darts are the nodes, and an unsew of any alpha keeps the names. Random maps
// hold several components from the start, so the ends of one frame carry several old names.
TEST(CellCensus, CarriesComponentsWithDartsAsNodes) {
  for (const unsigned n : {1u, 2u, 3u})
    for (const unsigned seed : {21u, 22u, 23u}) {
      std::mt19937 rng(seed);
      GMap m = random_map(n, seed);
      for (unsigned dim = 0; dim <= n; ++dim) ASSERT_FALSE(m.has_cell_ids(dim));
      CellCensus census;
      ASSERT_EQ(census.count(m), cell_counts(m));
      ASSERT_GT(census.count(m).back(), 1u);
      for (unsigned frame = 0; frame < 6; ++frame) {
        for (int k = 0; k < 12; ++k) {
          const unsigned i = rng() % (n + 1);
          const auto d = static_cast<Dart>(rng() % m.capacity());
          if (m.is_alive(d) && !m.is_free(i, d)) m.unsew(i, d);
        }
        const std::string where = "n " + std::to_string(n) + ", seed " + std::to_string(seed) +
                                  ", frame " + std::to_string(frame);
        ASSERT_EQ(census.count(m), cell_counts(m)) << where;
        EXPECT_TRUE(census.components_carried()) << where;
      }
    }
}

}  // namespace
}  // namespace morphomap
