#pragma once
// Random changes to a quad grid (tears, sews back, faces cut in two, edges cut) and brute-force
// oracles over its darts for the journal-driven caches (journal_test.cpp).

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"
#include "topology_test_support.hpp"

namespace morphomap::test {

inline Dart first_sewn(const GMap& m, unsigned i, Dart from = 0) {
  for (Dart x = from; x < m.capacity(); ++x)
    if (m.is_alive(x) && !m.is_free(i, x)) return x;
  return kNoDart;
}

// --- a grid torn at random ------------------------------------------------------------------

using Torn = std::vector<std::pair<Dart, Dart>>;  // alpha_2 partners unsewn

/// Unsews alpha_2 at `count` random sewn darts; the pairs unsewn are appended to `torn`.
inline void tear(GMap& m, std::mt19937& rng, unsigned count, Torn& torn) {
  for (unsigned k = 0; k < count; ++k) {
    std::vector<Dart> sewn;
    for (Dart x = 0; x < m.capacity(); ++x)
      if (m.is_alive(x) && !m.is_free(2, x)) sewn.push_back(x);
    if (sewn.empty()) return;
    const Dart x = sewn[std::uniform_int_distribution<std::size_t>(0, sewn.size() - 1)(rng)];
    torn.emplace_back(x, m.alpha(2, x));
    m.unsew(2, x);
  }
}

/// Sews back the first `count` torn pairs that still can be; returns how many it sewed.
inline unsigned sew_back(GMap& m, Torn& torn, unsigned count) {
  unsigned sewn = 0;
  for (auto it = torn.begin(); it != torn.end() && sewn < count;) {
    if (m.try_sew(2, it->first, it->second)) {
      ++sewn;
      it = torn.erase(it);
    } else {
      ++it;
    }
  }
  return sewn;
}

/// Cuts `count` random closed quads in two by unsewing alpha_1 at two opposite corners.
inline unsigned split_quads(GMap& m, std::mt19937& rng, unsigned count) {
  unsigned split = 0;
  for (int attempt = 0; attempt < 1000 && split < count; ++attempt) {
    const Dart x = std::uniform_int_distribution<Dart>(0, Dart(m.capacity() - 1))(rng);
    bool closed = m.is_alive(x);
    std::size_t darts = 0;
    if (closed)
      foreach_dart_of_cell(m, kFace, x, [&](Dart z) {
        ++darts;
        closed = closed && !m.is_free(0, z) && !m.is_free(1, z);
      });
    if (!closed || darts != 8) continue;
    const Dart opposite = m.alpha(1, m.alpha(0, m.alpha(1, m.alpha(0, x))));
    m.unsew(1, x);
    m.unsew(1, opposite);
    ++split;
  }
  return split;
}

/// One round of changes: "tear" (alpha_2 unsews), "sew back" (torn links), "split" (quads cut in
/// two), "cut edges" (alpha_0 unsews: edges split, faces opened) or anything else (nothing).
inline void play(GMap& m, std::mt19937& rng, const std::string& round, unsigned count, Torn& torn) {
  if (round == "tear") tear(m, rng, count, torn);
  if (round == "sew back") {
    EXPECT_GT(sew_back(m, torn, count), 0u);
  }
  if (round == "split") {
    EXPECT_EQ(split_quads(m, rng, count), count);
  }
  for (unsigned k = 0; round == "cut edges" && k < count; ++k)
    m.unsew(0, first_sewn(m, 0, std::uniform_int_distribution<Dart>(0, 400)(rng)));
  EXPECT_TRUE(m.is_valid()) << m.validate().message;
}

enum class Shape { per_face, blocks, dominoes };

/// Clusters of faces of a w x h quad grid (each with the points of its quads, point q at quad q):
/// one per face, 2 x 2 blocks, or overlapping horizontal dominoes (most faces in two clusters).
inline Clusters make_clusters(GMap& m, unsigned w, unsigned h, Shape shape) {
  m.enable_cell_ids(kFace);
  std::vector<std::vector<std::uint32_t>> quads;
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x) {
      const std::uint32_t q = y * w + x;
      if (shape == Shape::per_face) quads.push_back({q});
      if (shape == Shape::blocks && x % 2 == 0 && y % 2 == 0)
        quads.push_back({q, q + 1, q + w, q + w + 1});
      if (shape == Shape::dominoes && x + 1 < w) quads.push_back({q, q + 1});
    }
  std::vector<std::uint32_t> offsets{0}, points, cells;
  for (const auto& k : quads) {
    for (const std::uint32_t q : k) {
      points.push_back(q);
      cells.push_back(m.cell_id(kFace, 8 * q));
    }
    offsets.push_back(static_cast<std::uint32_t>(points.size()));
  }
  Clusters c;
  c.assign(kFace, offsets, points, offsets, cells);
  c.bind(m);
  return c;
}

/// cell id -> clusters holding it, from the clusters' cell lists (not their index).
inline std::vector<std::set<std::uint32_t>> clusters_by_cell(const GMap& m, const Clusters& c) {
  std::vector<std::set<std::uint32_t>> of(m.cell_id_capacity(c.cell_dimension()) + 1);
  for (std::uint32_t k = 0; k < c.size(); ++k)
    for (const std::uint32_t cell : c.cells(k))
      if (cell < of.size()) of[cell].insert(k);
  return of;
}

inline std::vector<ClusterPair> brute_neighbours(const GMap& m, const Clusters& c) {
  const unsigned d = c.cell_dimension();
  const auto of = clusters_by_cell(m, c);
  std::set<ClusterPair> pairs;
  for (Dart x = 0; x < m.capacity(); ++x) {
    if (!m.is_alive(x) || m.is_free(d, x)) continue;
    for (const std::uint32_t a : of[m.cell_id(d, x)])
      for (const std::uint32_t b : of[m.cell_id(d, m.alpha(d, x))])
        if (a != b) pairs.insert(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  }
  return {pairs.begin(), pairs.end()};
}

/// Every (d-1)-cell through which alpha_d sews a cell of A to a cell of B, {A, B} wanted, at its
/// smallest alpha_d-sewn dart (reference union-find for the (d-1)-cells), ascending.
inline std::vector<Dart> brute_shared(const GMap& m, const Clusters& c,
                                      const std::vector<ClusterPair>& wanted) {
  const unsigned d = c.cell_dimension();
  const auto label = test::cell_labels(test::read_alphas(m), d - 1);
  std::vector<Dart> smallest(m.capacity(), kNoDart);  // per label
  for (Dart x = 0; x < m.capacity(); ++x)
    if (m.is_alive(x) && !m.is_free(d, x)) smallest[label[x]] = std::min(smallest[label[x]], x);
  const auto of = clusters_by_cell(m, c);
  std::set<Dart> out;
  for (Dart x = 0; x < m.capacity(); ++x) {
    if (!m.is_alive(x) || m.is_free(d, x)) continue;
    const auto& here = of[m.cell_id(d, x)];
    const auto& there = of[m.cell_id(d, m.alpha(d, x))];
    for (const ClusterPair& p : wanted)
      if ((here.count(p.a) && there.count(p.b)) || (here.count(p.b) && there.count(p.a)))
        out.insert(smallest[label[x]]);
  }
  return {out.begin(), out.end()};
}

/// `count` wanted pairs: mostly neighbours (so cells are shared), some any two clusters.
inline std::vector<ClusterPair> pick_pairs(const Clusters& c, std::mt19937& rng,
                                           std::size_t count) {
  std::vector<ClusterPair> all(c.neighbours().begin(), c.neighbours().end());
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(std::min(all.size(), count - count / 5));
  std::uniform_int_distribution<std::uint32_t> any(0, static_cast<std::uint32_t>(c.size() - 1));
  while (all.size() < count) {
    const std::uint32_t a = any(rng), b = any(rng);
    if (a != b) all.push_back(a < b ? ClusterPair{a, b} : ClusterPair{b, a});
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

}  // namespace morphomap::test
