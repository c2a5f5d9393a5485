// What sew and unsew say they did to the cells (CellSplit, CellMerge) against what a reference
// count of the cells says happened (union-find over the involutions, topology_test_support.hpp),
// and cells_of_splits against the scan the modifiers did before the kernel said it (ids in use
// before and after a batch). Random batches over a quad grid and a hexahedral grid.

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "morphomap/topology/cell_changes.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "topology_test_support.hpp"

namespace morphomap {
namespace {

using test::cell_labels;
using test::count_labels;
using test::read_alphas;

std::vector<std::size_t> reference_cell_counts(const GMap& m) {
  const auto a = read_alphas(m);
  std::vector<std::size_t> counts;
  for (unsigned k = 0; k <= m.dimension(); ++k)
    counts.push_back(count_labels(a, cell_labels(a, k)));
  return counts;
}

void number_every_dimension(GMap& m) {
  for (unsigned k = 0; k <= m.dimension(); ++k) m.enable_cell_ids(k);
}

/// Darts not free for alpha_i, one per orbit of sew_mask(i), in a shuffled order.
std::vector<Dart> sewn_links(const GMap& m, unsigned i, std::mt19937& rng) {
  std::vector<Dart> out;
  foreach_orbit(m, m.sew_mask(i), [&](Dart d) {
    if (!m.is_free(i, d)) out.push_back(d);
  });
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

/// The old way: the k-cells whose id was not in use before, each by its smallest dart.
std::vector<Dart> cells_with_new_ids(const GMap& m, unsigned k,
                                     const std::set<std::uint32_t>& before) {
  std::vector<Dart> out;
  foreach_cell(m, k, [&](Dart d) {
    if (!before.count(m.cell_id(k, d))) out.push_back(d);
  });
  return out;
}

GMap hex_grid(unsigned w, unsigned h, unsigned d) {
  HexGridOptions o;
  o.width = w;
  o.height = h;
  o.depth = d;
  return make_hex_grid(o);
}

std::set<std::uint32_t> ids_in_use(const GMap& m, unsigned k) {
  std::set<std::uint32_t> ids;
  foreach_cell(m, k, [&](Dart d) { ids.insert(m.cell_id(k, d)); });
  return ids;
}

void check_sews_undo_unsews(GMap m, unsigned i, std::uint32_t seed) {
  std::mt19937 rng(seed);
  number_every_dimension(m);
  const unsigned n = m.dimension();
  std::vector<std::pair<Dart, Dart>> undone;
  for (const Dart d : sewn_links(m, i, rng)) {
    if (rng() % 3 != 0 || m.is_free(i, d)) continue;  // the partner side of one unsewn
    undone.emplace_back(d, m.alpha(i, d));
    m.unsew(i, d);
  }
  std::shuffle(undone.begin(), undone.end(), rng);
  for (const auto& [d, e] : undone) {
    const auto before = reference_cell_counts(m);
    const auto merges = m.sew(i, d, e);
    const auto after = reference_cell_counts(m);
    std::set<std::pair<unsigned, std::uint32_t>> in_use;
    for (unsigned k = 0; k <= n; ++k)
      for (const auto id : ids_in_use(m, k)) in_use.insert({k, id});
    for (unsigned k = 0; k <= n; ++k) {
      std::size_t at_k = 0;
      for (const CellMerge& c : merges) {
        if (c.dimension != k) continue;
        ++at_k;
        EXPECT_EQ(m.cell_id(k, c.dart), c.kept);
        EXPECT_FALSE(in_use.count({k, c.gone})) << "a merged-away id is not in use";
      }
      EXPECT_EQ(at_k, before[k] - after[k]) << "merges at dimension " << k << " = cells joined";
    }
    EXPECT_TRUE(m.last_splits().empty());
  }
  EXPECT_TRUE(m.is_valid()) << m.validate().message;
}

// A big map's first tear adds vertex cells within the room the columns kept when they were sized:
// no column is copied (its storage stays where it was), and the split vertices carry their values.
TEST(CellChanges, AFirstTearDoesNotMoveTheVertexColumns) {
  GMap m = make_quad_grid(64, 64);
  auto position = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  const glm::vec3* storage = position.column().values().data();
  const std::size_t vertices = m.cell_id_capacity(kVertex);
  std::size_t splits = 0;
  for (unsigned y = 0; y < 64; ++y) {  // the column of links between quads x = 31 and x = 32
    const Dart first = 8 * (y * 64 + 31);
    for (Dart d = first; d < first + 8; ++d)
      if (const Dart e = m.alpha(2, d); e != d && e / 8 == y * 64 + 32) {
        for (const CellSplit& s : m.unsew(2, d))
          if (s.dimension == kVertex) {
            ++splits;
            EXPECT_EQ(position.at_slot(s.id), position.at_slot(s.from));
          }
        break;
      }
  }
  EXPECT_EQ(splits, 65u);  // the 65 grid points on the cut
  EXPECT_EQ(m.cell_id_capacity(kVertex), vertices + 65);
  EXPECT_EQ(position.column().values().data(), storage);
}

TEST(CellChanges, UnsewSaysWhichCellsItSplitOff) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    GMap grid = make_quad_grid(6, 5);
    std::mt19937 rng(seed);
    number_every_dimension(grid);
    for (const Dart d : sewn_links(grid, 2, rng)) {
      if (rng() % 2 || grid.is_free(2, d)) continue;
      const auto before = reference_cell_counts(grid);
      const auto splits = grid.unsew(2, d);
      const auto after = reference_cell_counts(grid);
      for (unsigned k = 0; k <= 2; ++k) {
        std::size_t at_k = 0;
        for (const CellSplit& s : splits) {
          if (s.dimension != k) continue;
          ++at_k;
          EXPECT_NE(s.from, s.id);
          EXPECT_EQ(grid.cell_id(k, s.dart), s.id) << "the new piece holds its dart";
          EXPECT_EQ(grid.cell_id(k, s.from_dart), s.from) << "the old piece holds its dart";
        }
        EXPECT_EQ(at_k, after[k] - before[k]) << "splits at dimension " << k << " = new cells";
      }
      EXPECT_TRUE(grid.last_merges().empty());
    }
    EXPECT_TRUE(grid.is_valid()) << grid.validate().message;
  }
}

TEST(CellChanges, SewSaysWhichCellsItMerged) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    check_sews_undo_unsews(make_quad_grid(6, 5), 2, seed);
    check_sews_undo_unsews(make_quad_grid(4, 4), 1, seed);
    check_sews_undo_unsews(hex_grid(3, 2, 2), 3, seed);
  }
}

TEST(CellChanges, CellsOfSplitsAreTheCellsWithNewIds) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    GMap m = seed % 2 ? make_quad_grid(7, 6) : hex_grid(3, 3, 2);
    const unsigned i = m.dimension();  // tear faces (2-map) or volumes (3-map) apart
    std::mt19937 rng(seed);
    number_every_dimension(m);
    // a first batch frees nothing, a sew batch then frees ids that the second batch recycles
    for (int batch = 0; batch < 3; ++batch) {
      std::vector<std::set<std::uint32_t>> before;
      for (unsigned k = 0; k <= m.dimension(); ++k) before.push_back(ids_in_use(m, k));
      std::vector<CellSplit> splits;
      std::vector<std::pair<Dart, Dart>> cut;
      for (const Dart d : sewn_links(m, i, rng)) {
        if (rng() % 3 != 0 || m.is_free(i, d)) continue;
        cut.emplace_back(d, m.alpha(i, d));
        const auto s = m.unsew(i, d);
        splits.insert(splits.end(), s.begin(), s.end());
      }
      for (unsigned k = 0; k <= m.dimension(); ++k) {
        std::vector<Dart> reported;
        cells_of_splits(m, k, splits, SplitPieces::split_off, reported);
        EXPECT_EQ(reported, cells_with_new_ids(m, k, before[k]))
            << "seed " << seed << " batch " << batch << " dimension " << k;
      }
      if (batch == 0)  // sew half back: merged-away ids are free for the next batch
        for (std::size_t c = 0; c < cut.size(); c += 2) m.try_sew(i, cut[c].first, cut[c].second);
    }
  }
}

}  // namespace
}  // namespace morphomap
