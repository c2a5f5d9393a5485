// The change journal of the G-map kernel against what sew and unsew did, and the caches that
// update locally from it (cell darts, cluster memberships and neighbours, shared cells, cluster
// average) against two oracles: the full recomputation over a copy of the map (a copy has a
// journal of its own, so everything over it recomputes) and brute force over the darts.
#include <algorithm>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "journal_test_support.hpp"
#include "morphomap/clusters/cluster_average.hpp"
#include "morphomap/clusters/clusters.hpp"
#include "morphomap/clusters/shared_cells.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/cell_darts.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

void PrintTo(const ClusterPair& p, std::ostream* out) {
  *out << "(" << p.a << ", " << p.b << ")";
}

namespace {

using namespace test;

using Link = std::tuple<Dart, Dart, unsigned, bool>;  // a, b, alpha, linked

std::vector<Link> tail(const GMap& m, const JournalMark& mark) {
  const auto changes = m.changes_since(mark);
  EXPECT_TRUE(changes.has_value());
  std::vector<Link> out;
  if (changes)
    for (const LinkChange& c : *changes) out.emplace_back(c.a, c.b, c.alpha, c.linked);
  return out;
}

/// The links sew/unsew(i, d, ...) changes: (x, alpha_i x) for x in d's orbit over the sew mask,
/// the orbit found by the reference union-find. `d` first, then the others in ascending order.
std::vector<Link> expected_links(const GMap& m, unsigned i, Dart d, Dart e, bool linked) {
  const auto a = test::read_alphas(m);
  const auto orbit = test::ref_orbit(a, d, test::ref_sew_mask(m.dimension(), i));
  std::vector<Link> out{{d, e, i, linked}};
  for (const Dart x : orbit)
    if (x != d) out.emplace_back(x, linked ? kNoDart : a.alpha[i][x], i, linked);
  return out;
}

/// The journal's entries with the first kept in place and the rest sorted (the order inside one
/// orbit is the traversal's); partners set to kNoDart when `drop_b` (unknown before a sew).
std::vector<Link> canonical(std::vector<Link> v, bool drop_b = false) {
  if (drop_b)
    for (std::size_t k = 1; k < v.size(); ++k) std::get<1>(v[k]) = kNoDart;
  if (!v.empty()) std::sort(v.begin() + 1, v.end());
  return v;
}

TEST(Journal, UnsewAndSewRecordExactlyTheLinksTheyChangeInOrder) {
  for (const unsigned n : {2u, 3u}) {
    SCOPED_TRACE(n);
    GMap m = n == 2 ? make_quad_grid(3, 3) : make_hex_grid(2, 2, 1);
    m.enable_cell_ids(n);
    const Dart d = first_sewn(m, n), e = m.alpha(n, d);
    ASSERT_NE(d, kNoDart);
    const auto torn = expected_links(m, n, d, e, false);
    EXPECT_EQ(torn.size(), n == 2 ? 2u : 8u);  // an edge's two darts, a quad face's eight
    const JournalMark start = m.journal_mark();
    m.unsew(n, d);
    EXPECT_EQ(canonical(tail(m, start)), canonical(torn));
    const JournalMark between = m.journal_mark();
    EXPECT_EQ(between.epoch, start.epoch);
    EXPECT_EQ(between.position, start.position + torn.size());
    // refused operations record nothing
    EXPECT_FALSE(m.try_sew(n, d, d));
    EXPECT_THROW(m.unsew(n, d), TopologyError);
    EXPECT_TRUE(tail(m, between).empty());
    m.sew(n, d, e);
    const auto sewn = tail(m, between);
    EXPECT_EQ(canonical(sewn, true), canonical(expected_links(m, n, d, e, true), true));
    for (const auto& [a, b, alpha, linked] : sewn) EXPECT_EQ(m.alpha(n, a), b);  // now partners
    // from the first mark: the unsew's links, then the sew's
    auto all = tail(m, start);
    ASSERT_EQ(all.size(), 2 * torn.size());
    EXPECT_TRUE(std::equal(sewn.begin(), sewn.end(), all.begin() + torn.size()));
    all.resize(torn.size());
    EXPECT_EQ(canonical(all), canonical(torn));
    // a mark just taken has nothing after it
    EXPECT_TRUE(tail(m, m.journal_mark()).empty());
  }
}

TEST(Journal, EveryOtherChangeStartsANewEpoch) {
  using Op = void (*)(GMap&);
  const std::vector<std::pair<const char*, Op>> ops{
      {"link", [](GMap& m) { m.link(2, 0, 1); }},  // two darts of a boundary edge
      {"unlink", [](GMap& m) { m.unlink(2, first_sewn(m, 2)); }},
      {"add_dart", [](GMap& m) { m.add_dart(); }},
      {"append_darts", [](GMap& m) { m.append_darts(4); }},
      {"remove_top_cell", [](GMap& m) { m.remove_top_cell(0); }},
      {"compact", [](GMap& m) { m.compact(); }},
      {"enable_cell_ids",
       [](GMap& m) {
         ASSERT_FALSE(m.has_cell_ids(kEdge));
         m.enable_cell_ids(kEdge);
       }},
      {"rebuild_cell_ids", [](GMap& m) { m.rebuild_cell_ids(); }},
      {"alpha_array_for_building", [](GMap& m) { (void)m.alpha_array_for_building(0); }},
      {"cell_ids_for_building", [](GMap& m) { (void)m.cell_ids_for_building(kVertex); }},
      {"copy assignment",
       [](GMap& m) {
         const GMap other = make_quad_grid(3, 3);
         m = other;
       }},
  };
  for (const auto& [name, op] : ops) {
    SCOPED_TRACE(name);
    GMap m = make_quad_grid(3, 3);
    ASSERT_TRUE(m.is_free(2, 0) && m.is_free(2, 1));
    m.unsew(2, first_sewn(m, 2));  // a non-empty history to lose
    const JournalMark before = m.journal_mark();
    op(m);
    EXPECT_FALSE(m.changes_since(before).has_value());
    EXPECT_NE(m.journal_mark().epoch, before.epoch);
    EXPECT_TRUE(tail(m, m.journal_mark()).empty());
  }
  // copies: the copy has a history of its own, the original keeps its own
  GMap m = make_quad_grid(3, 3);
  const JournalMark before = m.journal_mark();
  m.unsew(2, first_sewn(m, 2));
  const GMap copy(m);
  EXPECT_FALSE(copy.changes_since(before).has_value());
  EXPECT_NE(copy.journal_mark().epoch, m.journal_mark().epoch);
  EXPECT_EQ(tail(m, before).size(), 2u);
  // numbering an already numbered dimension changes nothing and keeps the history
  const JournalMark kept = m.journal_mark();
  m.enable_cell_ids(kVertex);
  EXPECT_TRUE(tail(m, kept).empty());
}

TEST(Journal, TwoMapsNeverShareAnEpoch) {
  std::set<std::uint64_t> epochs;
  std::vector<GMap> maps;
  for (int k = 0; k < 4; ++k) maps.push_back(make_quad_grid(2, 2));
  maps.emplace_back(2);
  maps.emplace_back(2);
  for (const GMap& m : maps) epochs.insert(m.journal_mark().epoch);
  EXPECT_EQ(epochs.size(), maps.size());
  for (std::size_t a = 0; a < maps.size(); ++a)
    for (std::size_t b = 0; b < maps.size(); ++b)
      if (a != b) {
        EXPECT_FALSE(maps[a].changes_since(maps[b].journal_mark()).has_value());
      }
}

TEST(Journal, OldMarksGiveNothingOnceTheJournalPassesItsBound) {
  // 2 x 1 quads (16 darts: the bound is 4096) and 40 x 20 (6400 darts: the bound is the darts)
  for (const auto& [w, h] : {std::pair{2u, 1u}, std::pair{40u, 20u}}) {
    GMap m = make_quad_grid(w, h);
    const std::size_t bound = std::max<std::size_t>(4096, m.capacity());
    SCOPED_TRACE(bound);
    const Dart d = first_sewn(m, 2), e = m.alpha(2, d);
    const JournalMark start = m.journal_mark();
    bool sewn = true;
    for (std::size_t records = 0; records < bound; records += 2, sewn = !sewn)
      sewn ? (void)m.unsew(2, d) : (void)m.sew(2, d, e);  // two links each
    const auto full = m.changes_since(start);
    ASSERT_TRUE(full.has_value());
    EXPECT_EQ(full->size(), bound);
    const JournalMark late = m.journal_mark();
    sewn ? (void)m.unsew(2, d) : (void)m.sew(2, d, e);
    EXPECT_FALSE(m.changes_since(start).has_value());
    // the oldest half went, not the recent changes: a mark taken lately still reads its tail
    const auto since = m.changes_since(late);
    ASSERT_TRUE(since.has_value());
    EXPECT_EQ(since->size(), 2u);
    const JournalMark fresh = m.journal_mark();
    sewn = !sewn;
    sewn ? (void)m.unsew(2, d) : (void)m.sew(2, d, e);
    EXPECT_EQ(tail(m, fresh).size(), 2u);
  }
}

// --- CellDarts ---------------------------------------------------------------------------------

/// Per cell id: the smallest dart of the orbit holding it (union-find), kNoDart for unused ids.
std::vector<Dart> brute_cell_darts(const GMap& m, unsigned dim) {
  const auto label = test::cell_labels(test::read_alphas(m), dim);
  std::vector<Dart> out(m.cell_id_capacity(dim), kNoDart);
  for (Dart x = 0; x < m.capacity(); ++x) {
    if (!m.is_alive(x)) continue;
    Dart& slot = out[m.cell_id(dim, x)];
    EXPECT_TRUE(slot == kNoDart || slot == label[x]) << "cell ids disagree with orbits at " << x;
    slot = label[x];
  }
  return out;
}

void expect_same_cell_darts(const GMap& m, const CellDarts& kept, unsigned dim) {
  const auto brute = brute_cell_darts(m, dim);
  const GMap copy(m);
  CellDarts full;
  full.sync(copy, dim);
  EXPECT_TRUE(full.last_sync_was_full());
  const std::size_t ids = std::max({brute.size(), kept.size(), full.size()}) + 2;
  for (std::uint32_t c = 0; c < ids; ++c) {
    const Dart want = c < brute.size() ? brute[c] : kNoDart;
    ASSERT_EQ(kept.dart_of(m, c), want) << "dim " << dim << " cell " << c;
    ASSERT_EQ(full.dart_of(copy, c), want) << "dim " << dim << " cell " << c;
  }
}

TEST(CellDarts, LocalSyncsOverTearsSewsAndSplitsEqualFullSyncsAndBruteForce) {
  GMap m = make_quad_grid(24, 16);
  for (unsigned dim = 0; dim <= 2; ++dim) m.enable_cell_ids(dim);
  std::mt19937 rng(11);
  Torn torn;
  CellDarts kept[3];
  for (unsigned dim = 0; dim <= 2; ++dim) {
    kept[dim].sync(m, dim);
    EXPECT_TRUE(kept[dim].last_sync_was_full());
    expect_same_cell_darts(m, kept[dim], dim);
  }
  const std::vector<const char*> rounds{"tear",  "tear",      "tear",     "sew back", "quiet",
                                        "split", "cut edges", "sew back", "tear"};
  for (const char* round : rounds) {
    SCOPED_TRACE(round);
    const std::string r = round;
    play(m, rng, r, 12, torn);
    for (unsigned dim = 0; dim <= 2; ++dim) {
      kept[dim].sync(m, dim);
      EXPECT_FALSE(kept[dim].last_sync_was_full()) << "dim " << dim;
      const auto walked = kept[dim].walked_cells();
      EXPECT_EQ(std::set<std::uint32_t>(walked.begin(), walked.end()).size(), walked.size());
      if (r == "quiet") {
        EXPECT_TRUE(walked.empty());
      }
      expect_same_cell_darts(m, kept[dim], dim);
    }
  }
  // another dimension with the same table: recomputed, and right
  kept[0].sync(m, kFace);
  EXPECT_TRUE(kept[0].last_sync_was_full());
  expect_same_cell_darts(m, kept[0], kFace);
}

TEST(CellDarts, RefusesADimensionWithoutCellIds) {
  const GMap m = make_quad_grid(2, 2);
  ASSERT_FALSE(m.has_cell_ids(kEdge));
  CellDarts table;
  EXPECT_THROW(table.sync(m, kEdge), std::logic_error);
}

// --- clusters ------------------------------------------------------------------------------------

std::vector<ClusterPair> full_neighbours(const GMap& m, const Clusters& c) {
  const GMap copy(m);
  Clusters fresh = c;
  fresh.rebuild_neighbours(copy);
  EXPECT_TRUE(fresh.last_neighbours_were_full());
  return {fresh.neighbours().begin(), fresh.neighbours().end()};
}

std::vector<ClusterPair> neighbours_of(const Clusters& c) {
  return {c.neighbours().begin(), c.neighbours().end()};
}

TEST(ClustersJournal, LocalNeighbourUpdatesEqualFullOnesOverTearsSewsAndSplits) {
  for (const Shape shape : {Shape::per_face, Shape::blocks, Shape::dominoes}) {
    SCOPED_TRACE(static_cast<int>(shape));
    GMap m = make_quad_grid(16, 12);
    Clusters c = make_clusters(m, 16, 12, shape);
    c.rebuild_neighbours(m);
    EXPECT_TRUE(c.last_neighbours_were_full());
    EXPECT_EQ(neighbours_of(c), brute_neighbours(m, c));
    std::mt19937 rng(5 + static_cast<unsigned>(shape));
    Torn torn;
    const std::vector<const char*> rounds{"tear", "tear",  "quiet", "sew back",
                                          "tear", "split", "tear",  "sew back"};
    for (const char* round : rounds) {
      SCOPED_TRACE(round);
      const std::string r = round;
      std::vector<std::set<std::uint32_t>> before;  // per dart: the clusters of its face
      const auto of_before = clusters_by_cell(m, c);
      for (Dart x = 0; x < m.capacity(); ++x) before.push_back(of_before[m.cell_id(kFace, x)]);
      play(m, rng, r, 4, torn);
      // adopting: the same memberships as a full adopt over a copy, and every dart's face in the
      // clusters its face was in (a piece of a split face in those of the face it came from)
      GMap copy(m);
      Clusters fully = c;
      const std::uint64_t memberships = c.membership_revision();
      const std::size_t joined = c.adopt_split_cells(m);
      EXPECT_EQ(fully.adopt_split_cells(copy), joined);
      EXPECT_EQ(joined, r == "split" ? 4u : 0u);
      EXPECT_EQ(c.membership_revision() != memberships, joined > 0);
      for (std::uint32_t k = 0; k < c.size(); ++k)
        ASSERT_TRUE(std::ranges::equal(c.cells(k), fully.cells(k))) << "cluster " << k;
      const auto of = clusters_by_cell(m, c);
      for (Dart x = 0; x < m.capacity(); ++x)
        ASSERT_EQ(of[m.cell_id(kFace, x)], before[x]) << "dart " << x;
      const auto previous = neighbours_of(c);
      const std::uint64_t revision = c.revision();
      c.rebuild_neighbours(m);
      EXPECT_EQ(c.last_neighbours_were_full(), joined > 0);  // new memberships: recomputed
      const auto expected = brute_neighbours(m, c);
      EXPECT_EQ(neighbours_of(c), expected);
      EXPECT_EQ(full_neighbours(m, c), expected);
      if (joined == 0) {
        EXPECT_EQ(c.revision() != revision, expected != previous);
      }
      if (r == "tear" && shape == Shape::per_face) {
        EXPECT_NE(expected, previous);
      }
      // nothing changed since: same pairs, same revision, and no recomputation
      const std::uint64_t settled = c.revision();
      c.rebuild_neighbours(m);
      EXPECT_FALSE(c.last_neighbours_were_full());
      EXPECT_EQ(c.revision(), settled);
    }
  }
}

TEST(ClustersJournal, ManyTearsAreCountedLocallyWithTheSamePairs) {
  GMap m = make_quad_grid(16, 12);
  Clusters c = make_clusters(m, 16, 12, Shape::per_face);
  c.rebuild_neighbours(m);
  std::mt19937 rng(9);
  Torn torn;
  // more pairs than the clusters hold cells: tears only take link counts off, nothing is rechecked
  tear(m, rng, 250, torn);
  c.rebuild_neighbours(m);
  EXPECT_FALSE(c.last_neighbours_were_full());
  EXPECT_EQ(neighbours_of(c), brute_neighbours(m, c));
  tear(m, rng, 3, torn);  // and local again after it
  c.rebuild_neighbours(m);
  EXPECT_FALSE(c.last_neighbours_were_full());
  EXPECT_EQ(neighbours_of(c), brute_neighbours(m, c));
}

// rebuild_neighbours promises the pairs of a full recomputation whatever changed; these change
// which darts make up the clusters' cells by other involutions than alpha_d.
TEST(ClustersJournal, NeighboursAfterFacesMergedByAnAlpha1SewEqualAFullRecompute) {
  GMap m = make_quad_grid(6, 6);
  Clusters c = make_clusters(m, 6, 6, Shape::per_face);
  c.rebuild_neighbours(m);
  // quads 0 and 35 (opposite corners of the grid), each opened at one corner, then joined there
  const Dart f = 0, g = 8 * 35;
  m.unsew(1, f);
  m.unsew(1, g);
  c.adopt_split_cells(m);
  c.rebuild_neighbours(m);
  ASSERT_EQ(neighbours_of(c), brute_neighbours(m, c));
  m.sew(1, f, g);  // one face now: quad 35's id is freed, its darts join quad 0's face
  ASSERT_TRUE(m.is_valid());
  ASSERT_EQ(m.cell_id(kFace, g), m.cell_id(kFace, f));
  ASSERT_NE(m.cell_id(kFace, f), c.cells(35)[0]);
  EXPECT_EQ(c.adopt_split_cells(m), 0u);
  c.rebuild_neighbours(m);
  EXPECT_EQ(neighbours_of(c), brute_neighbours(m, c));
  EXPECT_EQ(neighbours_of(c), full_neighbours(m, c));
}

TEST(ClustersJournal, NeighboursAfterAFaceSplitWithoutAdoptingEqualAFullRecompute) {
  GMap m = make_quad_grid(6, 6);
  Clusters c = make_clusters(m, 6, 6, Shape::per_face);
  c.rebuild_neighbours(m);
  std::mt19937 rng(3);
  ASSERT_EQ(split_quads(m, rng, 3), 3u);  // the new pieces are in no cluster yet
  c.rebuild_neighbours(m);
  EXPECT_EQ(neighbours_of(c), brute_neighbours(m, c));
  EXPECT_EQ(neighbours_of(c), full_neighbours(m, c));
}

// --- shared cells ----------------------------------------------------------------------------

TEST(SharedCellsJournal, FewAndManyPairsEqualTheBruteForceOverTearingRounds) {
  for (const Shape shape : {Shape::per_face, Shape::blocks, Shape::dominoes}) {
    SCOPED_TRACE(static_cast<int>(shape));
    GMap m = make_quad_grid(16, 12);
    Clusters c = make_clusters(m, 16, 12, shape);
    c.rebuild_neighbours(m);
    std::mt19937 rng(21);
    Torn torn;
    SharedCellsScratch scratch;
    std::vector<Dart> got;
    for (const char* round : {"tear", "tear", "sew back", "split", "cut edges"}) {
      SCOPED_TRACE(round);
      play(m, rng, round, 6, torn);
      c.adopt_split_cells(m);
      c.rebuild_neighbours(m);
      // few pairs: walked from the clusters' cells (4 x walk <= memberships); many: the scan
      const std::size_t many = c.size() * 3 / 4;
      for (const std::size_t count : {std::size_t{6}, many}) {
        const auto wanted = pick_pairs(c, rng, count);
        std::size_t walk = 0;
        for (const ClusterPair& p : wanted)
          walk += std::min(c.cells(p.a).size(), c.cells(p.b).size());
        EXPECT_EQ(walk * 4 <= c.cell_memberships(), count == 6) << "the path meant is not taken";
        const auto expected = brute_shared(m, c, wanted);
        EXPECT_FALSE(expected.empty());
        shared_cells(m, c, wanted, got, scratch);
        EXPECT_EQ(got, expected) << count << " pairs";
      }
    }
  }
}

// Clusters of edges in a 2-map: a vertex joins several pairs of edges, so its smallest alpha_1-sewn
// dart need not lie between the wanted clusters.
TEST(SharedCellsJournal, EdgeClustersOfA2MapEqualTheBruteForceOnBothPaths) {
  GMap m = make_quad_grid(4, 4);
  m.enable_cell_ids(kEdge);
  const auto edges = static_cast<std::uint32_t>(m.cell_id_capacity(kEdge));
  std::vector<std::uint32_t> offsets(edges + 1), items(edges);
  for (std::uint32_t k = 0; k < edges; ++k) {
    offsets[k + 1] = k + 1;
    items[k] = k;
  }
  Clusters c;
  c.assign(kEdge, offsets, items, offsets, items);
  c.rebuild_neighbours(m);
  ASSERT_EQ(neighbours_of(c), brute_neighbours(m, c));
  std::mt19937 rng(8);
  SharedCellsScratch scratch;
  std::vector<Dart> got;
  for (const std::size_t count : {std::size_t{2}, std::size_t{30}}) {
    for (int trial = 0; trial < 10; ++trial) {
      const auto wanted = pick_pairs(c, rng, count);
      ASSERT_EQ(wanted.size() * 4 <= edges, count == 2);  // one cell a cluster: the local path
      shared_cells(m, c, wanted, got, scratch);
      ASSERT_EQ(got, brute_shared(m, c, wanted)) << count << " pairs, trial " << trial;
    }
  }
}

// --- cluster average -------------------------------------------------------------------------

/// Two frames of random points, one point per quad.
AnimationFunctionsSet random_motion(std::uint32_t points, unsigned seed) {
  MotionInfo info;
  info.points = points;
  info.frames = 2;
  AnimationFunctionsSet afs(info);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (std::uint32_t f = 0; f < 2; ++f)
    for (std::uint32_t p = 0; p < points; ++p) afs.set_point(f, p, {u(rng), u(rng), u(rng)});
  return afs;
}

/// The cluster average of every vertex id (unused ids keep a marker value) with `cache`.
std::vector<glm::vec3> average(GMap& m, const Clusters& c, const AnimationFunctionsSet& afs,
                               ClusterAverageCache& cache) {
  if (!m.has_attribute(kVertex, "rest_position"))
    m.add_attribute<glm::vec3>(kVertex, "rest_position").column().values() =
        m.attribute<glm::vec3>(kVertex, kPositionAttribute).column().values();
  const auto& rest = m.attribute<glm::vec3>(kVertex, "rest_position").column().values();
  EXPECT_EQ(rest.size(), m.cell_id_capacity(kVertex));
  std::vector<glm::vec3> out(rest.size(), glm::vec3(-7.0f));
  cluster_average_positions(m, c, afs.frame(1), afs.frame(0), rest, out, cache);
  return out;
}

bool same_bytes(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

TEST(ClusterAverageJournal, AKeptCacheGivesTheBytesOfAFreshOneOverTearsSewsAndSplits) {
  const unsigned w = 16, h = 12;
  GMap m = make_quad_grid(w, h);
  Clusters c = make_clusters(m, w, h, Shape::dominoes);
  const AnimationFunctionsSet afs = random_motion(w * h, 17);
  std::mt19937 rng(17);
  Torn torn;
  ClusterAverageCache kept;
  const std::vector<const char*> rounds{"start",    "tear", "tear",  "quiet",
                                        "sew back", "tear", "split", "tear"};
  for (const char* round : rounds) {
    SCOPED_TRACE(round);
    const std::string r = round;
    play(m, rng, r, 4, torn);
    c.adopt_split_cells(m);
    const auto got = average(m, c, afs, kept);
    EXPECT_EQ(kept.last_sync_was_full(), !(r == "tear" || r == "quiet"));
    GMap copy(m);
    ClusterAverageCache fresh;
    EXPECT_TRUE(same_bytes(got, average(copy, c, afs, fresh)));
    EXPECT_TRUE(fresh.last_sync_was_full());
    const std::size_t ids = m.cell_id_capacity(kVertex);
    // and the lists themselves: the points of the clusters of the faces around each vertex
    const auto of = clusters_by_cell(m, c);
    std::vector<std::uint8_t> seen(ids, 0);
    for (Dart v = 0; v < m.capacity(); ++v) {
      const std::uint32_t vc = m.cell_id(kVertex, v);
      if (seen[vc]++) continue;
      std::set<std::uint32_t> points;
      foreach_dart_of_cell(m, kVertex, v, [&](Dart x) {
        for (const std::uint32_t k : of[m.cell_id(kFace, x)])
          points.insert(c.points(k).begin(), c.points(k).end());
      });
      ASSERT_TRUE(std::ranges::equal(kept.points_of_vertex(vc), points)) << "vertex " << vc;
      ASSERT_TRUE(std::ranges::equal(fresh.points_of_vertex(vc), points)) << "vertex " << vc;
    }
  }
}

// The cache knows its clusters by address and membership revision; clusters replaced by a copy of
// others (a restored checkpoint, another clusterer's result) hold other memberships.
TEST(ClusterAverageJournal, ClustersReplacedByACopyOfOthersAreListedAgain) {
  GMap m = make_quad_grid(8, 8);
  Clusters c = make_clusters(m, 8, 8, Shape::per_face);
  const Clusters blocks = make_clusters(m, 8, 8, Shape::blocks);
  // both assigned once: with a per-object counter their revisions were equal, which fooled the
  // cache
  const AnimationFunctionsSet afs = random_motion(64, 4);
  ClusterAverageCache kept;
  const auto per_face = average(m, c, afs, kept);
  c = blocks;
  const auto got = average(m, c, afs, kept);
  ClusterAverageCache fresh;
  const auto expected = average(m, blocks, afs, fresh);
  ASSERT_FALSE(same_bytes(per_face, expected));  // the two clusterings move vertices differently
  EXPECT_TRUE(same_bytes(got, expected));
}

}  // namespace
}  // namespace morphomap
