// The SDK's per-frame routines against plain oracles: the bucket-grid nearest centre against a
// comparison with every centre, parallel pair sensing against a serial loop, the parallel cluster
// average against the serial walk it replaces, and the flat mesh's local update against a
// rebuild from scratch.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "flat_mesh_test_support.hpp"
#include "morphomap/clusters/cluster_average.hpp"
#include "morphomap/clusters/clusters.hpp"
#include "morphomap/clusters/nearest_cell.hpp"
#include "morphomap/clusters/pair_stretch.hpp"
#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint32_t brute_nearest(const std::vector<glm::vec3>& centres,
                            const std::vector<std::uint8_t>& usable, const glm::vec3& q) {
  float best = std::numeric_limits<float>::infinity();
  std::uint32_t seed = kNone;
  for (std::uint32_t c = 0; c < centres.size(); ++c) {
    if (!usable[c]) continue;
    const glm::vec3 e = centres[c] - q;
    const float d2 = e.x * e.x + e.y * e.y + e.z * e.z;
    if (d2 < best) best = d2, seed = c;
  }
  return seed;
}

AnimationFunctionsSet one_frame(const std::vector<glm::vec3>& points) {
  MotionInfo info;
  info.points = static_cast<std::uint32_t>(points.size());
  info.frames = 1;
  AnimationFunctionsSet afs(info);
  for (std::uint32_t p = 0; p < points.size(); ++p) afs.set_point(0, p, points[p]);
  return afs;
}

TEST(NearestCentres, MatchesComparingWithEveryCentreIn2DAnd3DWithTiesAndOutsiders) {
  std::mt19937 rng(7);
  for (const bool flat : {true, false}) {
    std::uniform_real_distribution<float> u(0.0f, 10.0f);
    std::vector<glm::vec3> centres;
    for (int i = 0; i < 3000; ++i) centres.push_back({u(rng), u(rng), flat ? 0.0f : u(rng)});
    // exact duplicates and a regular lattice make ties the lowest index must win
    for (int i = 0; i < 200; ++i) centres.push_back(centres[static_cast<std::size_t>(i) * 7]);
    for (int x = 0; x < 20; ++x)
      for (int y = 0; y < 20; ++y) centres.push_back({x * 0.5f, y * 0.5f, 0.0f});
    std::vector<std::uint8_t> usable(centres.size(), 1);
    for (std::size_t c = 0; c < usable.size(); c += 5) usable[c] = 0;
    std::vector<glm::vec3> queries;
    std::uniform_real_distribution<float> wide(-5.0f, 15.0f);  // some outside the centres' box
    for (int i = 0; i < 2000; ++i)
      queries.push_back({wide(rng), wide(rng), flat ? 0.0f : wide(rng)});
    for (int x = 0; x < 20; ++x) queries.push_back({x * 0.5f + 0.25f, 0.25f, 0.0f});  // equidistant
    const AnimationFunctionsSet afs = one_frame(queries);
    std::vector<std::uint32_t> nearest;
    nearest_centres(centres, usable, afs.frame(0), nearest);
    ASSERT_EQ(nearest.size(), queries.size());
    for (std::size_t q = 0; q < queries.size(); ++q)
      ASSERT_EQ(nearest[q], brute_nearest(centres, usable, queries[q])) << "query " << q;
  }
}

TEST(NearestCentres, NoUsableCentreGivesNone) {
  const std::vector<glm::vec3> centres{{0, 0, 0}, {1, 1, 1}};
  const std::vector<std::uint8_t> usable{0, 0};
  const AnimationFunctionsSet afs = one_frame({{0.5f, 0.5f, 0.5f}});
  std::vector<std::uint32_t> nearest;
  nearest_centres(centres, usable, afs.frame(0), nearest);
  EXPECT_EQ(nearest, std::vector<std::uint32_t>{kNone});
}

TEST(SenseStretchedPairs, MatchesASerialLoopOverManyChunksAndNamesTheFirstBadPair) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<glm::vec3> rest_points, now_points;
  for (int i = 0; i < 5000; ++i) {
    rest_points.push_back({u(rng), u(rng), u(rng)});
    now_points.push_back(rest_points.back() * (0.5f + u(rng)));
  }
  rest_points[1] = rest_points[0];  // a zero rest distance counts as 0
  const AnimationFunctionsSet rest = one_frame(rest_points), now = one_frame(now_points);
  std::vector<PointPair> candidates;
  std::uniform_int_distribution<std::uint32_t> pick(0, 4999);
  for (int i = 0; i < 100000; ++i) candidates.push_back({pick(rng), pick(rng)});
  candidates.push_back({0, 1});
  for (const bool relative : {true, false}) {
    PairStretchOptions options;
    options.relative = relative;
    options.threshold = relative ? 1.3f : 0.8f;
    std::vector<PointPair> expected;
    float largest = 0.0f;
    for (const auto& [a, b] : candidates) {
      const float d = glm::distance(now_points[a], now_points[b]);
      const float r = glm::distance(rest_points[a], rest_points[b]);
      const float value = relative ? (r > 0.0f ? d / r : 0.0f) : d;
      largest = std::max(largest, value);
      if (value > options.threshold) expected.push_back({a, b});
    }
    std::vector<PointPair> sensed;
    PairStretchScratch scratch;
    const double got =
        sense_stretched_pairs(now.frame(0), rest.frame(0), candidates, options, sensed, scratch);
    EXPECT_EQ(got, static_cast<double>(largest));
    ASSERT_GT(expected.size(), 1000u);
    EXPECT_TRUE(sensed == expected);
  }
  candidates[70000] = {5000, 2};
  candidates[90000] = {3, 6000};
  std::vector<PointPair> sensed;
  PairStretchScratch scratch;
  try {
    sense_stretched_pairs(now.frame(0), rest.frame(0), candidates, {}, sensed, scratch);
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("pair 70000 (5000, 2)"), std::string::npos) << e.what();
  }
}

/// A 30 x 20 grid, one cluster per face holding its point, and some interior edges unsewn.
struct TornGrid {
  GMap map = make_quad_grid(30, 20);
  Clusters clusters;
  std::vector<Dart> created_vertices;  // one dart of each vertex cell the unsews made
  TornGrid() {
    map.enable_cell_ids(kFace);
    const std::uint32_t n = 30 * 20;
    std::vector<std::uint32_t> offsets(n + 1), points(n), cells(n);
    for (std::uint32_t p = 0; p < n; ++p) {
      offsets[p + 1] = p + 1;
      points[p] = p;
      cells[p] = map.cell_id(kFace, 8 * p);
    }
    clusters.assign(kFace, offsets, points, offsets, cells);
    auto position = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
    map.add_attribute<glm::vec3>(kVertex, "rest_position").column().values() =
        position.column().values();
  }
  /// Unsews every alpha_2-sewn dart d with d % stride == phase; returns the darts of new vertices.
  void tear(unsigned stride, unsigned phase) {
    const std::size_t before = map.cell_id_capacity(kVertex);
    for (Dart d = phase; d < map.capacity(); d += stride)
      if (!map.is_free(2, d)) map.unsew(2, d);
    created_vertices.clear();
    std::vector<std::uint8_t> seen(map.cell_id_capacity(kVertex), 0);
    for (Dart d = 0; d < map.capacity(); ++d) {
      const std::uint32_t c = map.cell_id(kVertex, d);
      if (c >= before && !seen[c]) seen[c] = 1, created_vertices.push_back(d);
    }
  }
};

TEST(FlatMesh, UpdateAfterUnsewsEqualsARebuildAndCornersAreTheCornerDartsVertices) {
  TornGrid grid;
  FlatMesh updated;
  updated.rebuild(grid.map);
  EXPECT_EQ(updated.face_count(), 600u);
  for (const auto& [stride, phase] : {std::pair{37u, 2u}, std::pair{11u, 5u}}) {
    grid.tear(stride, phase);
    ASSERT_FALSE(grid.created_vertices.empty());
    EXPECT_TRUE(updated.update(grid.map)) << "unsews only: patched, not rebuilt";
    EXPECT_GT(updated.updated_corners().size(), 0u);
    FlatMesh fresh;
    fresh.rebuild(grid.map);
    // the same faces (by their smallest dart; a torn-off piece may be walked the other way round
    // by a rebuild), with the same vertices, and the same positions
    const auto faces_of = [&](const FlatMesh& mesh) {
      std::vector<std::vector<std::uint32_t>> faces(grid.map.capacity());
      for (std::size_t f = 0; f < mesh.face_count(); ++f) {
        Dart smallest = mesh.face_darts()[f];
        foreach_dart_of_cell(grid.map, kFace, smallest,
                             [&](Dart x) { smallest = std::min(smallest, x); });
        auto& corners = faces[smallest];
        corners.assign(mesh.corners().begin() + mesh.face_offsets()[f],
                       mesh.corners().begin() + mesh.face_offsets()[f + 1]);
        std::sort(corners.begin(), corners.end());
      }
      return faces;
    };
    const auto a = faces_of(updated), b = faces_of(fresh);
    EXPECT_TRUE(a == b);
    EXPECT_TRUE(std::equal(updated.positions().begin(), updated.positions().end(),
                           fresh.positions().begin(), fresh.positions().end()));
    for (std::size_t f = 0; f < updated.face_count(); ++f) {
      Dart x = updated.face_darts()[f];
      for (std::uint32_t k = updated.face_offsets()[f]; k < updated.face_offsets()[f + 1]; ++k) {
        ASSERT_EQ(updated.corners()[k], grid.map.cell_id(kVertex, x));
        x = grid.map.alpha(1, grid.map.alpha(0, x));
      }
    }
  }
}

TEST(FlatMesh, NeighbourFacesRunTheirSharedEdgeInOppositeDirections) {
  const GMap map = make_quad_grid(5, 4);
  FlatMesh mesh;
  mesh.rebuild(map);
  // every directed edge (u, v) appears once: a consistently oriented surface
  const auto directed = test::directed_edges(mesh);
  EXPECT_EQ(std::adjacent_find(directed.begin(), directed.end()), directed.end());
  EXPECT_EQ(directed.size(), 20u * 4u);
}

TEST(ClusterAveragePositions, MatchesTheSerialWalkOverVerticesBitForBit) {
  TornGrid grid;
  grid.tear(13, 2);
  MotionInfo info;
  info.points = 600;
  info.frames = 2;
  AnimationFunctionsSet afs(info);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (std::uint32_t p = 0; p < 600; ++p) {
    afs.set_point(0, p, {u(rng), u(rng), u(rng)});
    afs.set_point(1, p, {u(rng), u(rng), u(rng)});
  }
  auto rest = grid.map.attribute<glm::vec3>(kVertex, "rest_position").column().values();
  std::vector<glm::vec3> got(rest.size()), expected(rest.size());
  ClusterAverageCache cache;
  cluster_average_positions(grid.map, grid.clusters, afs.frame(1), afs.frame(0), rest, got, cache);
  // the oracle: a serial walk with stamps per vertex cell, summing in ascending point order (the
  // order the routine documents, so that the bits are comparable)
  const FrameView now = afs.frame(1), then = afs.frame(0);
  std::vector<std::uint32_t> face_stamp(grid.map.cell_id_capacity(kFace), kNone),
      point_stamp(600, kNone);
  std::vector<std::uint32_t> followed;
  foreach_cell(grid.map, kVertex, [&](Dart v) {
    const std::uint32_t vc = grid.map.cell_id(kVertex, v);
    followed.clear();
    foreach_dart_of_cell(grid.map, kVertex, v, [&](Dart x) {
      const std::uint32_t f = grid.map.cell_id(kFace, x);
      if (face_stamp[f] == vc) return;
      face_stamp[f] = vc;
      for (const std::uint32_t k : grid.clusters.clusters_of_cell(f))
        for (const std::uint32_t p : grid.clusters.points(k)) {
          if (point_stamp[p] == vc) continue;
          point_stamp[p] = vc;
          followed.push_back(p);
        }
    });
    std::sort(followed.begin(), followed.end());
    glm::dvec3 sum(0.0);
    for (const std::uint32_t p : followed) sum += glm::dvec3(now[p]) - glm::dvec3(then[p]);
    const auto count = followed.size();
    const glm::dvec3 r(rest[vc]);
    expected[vc] = glm::vec3(count ? r + sum / static_cast<double>(count) : r);
  });
  EXPECT_TRUE(got == expected);
}

}  // namespace
}  // namespace morphomap
