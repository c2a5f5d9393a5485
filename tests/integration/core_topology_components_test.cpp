// The core pack's clusterer, selector and modifiers through the real engine: NearestPoint against
// a brute-force nearest search, CellsOfCluster against the clusters, Sew undoing an Unsew, and
// DeleteCells removing exactly the cells asked for.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core_components_support.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap::host {
namespace {

using test::BuiltMap;
using test::load_run;
using ::testing::HasSubstr;

/// A motion of two frames: `points` at frame 0, and every point moved far at frame 1 (so a
/// clusterer that read the wrong frame would give other clusters).
std::shared_ptr<const MotionSource> two_frames(const std::vector<glm::vec3>& points) {
  MotionInfo info;
  info.points = static_cast<std::uint32_t>(points.size());
  info.frames = 2;
  auto motion = std::make_shared<AnimationFunctionsSet>(info);
  for (std::uint32_t p = 0; p < info.points; ++p) {
    motion->set_point(0, p, points[p]);
    motion->set_point(1, p, glm::vec3(100.0f * static_cast<float>(p % 3), -50.0f, 7.0f));
  }
  return motion;
}

/// Deterministic points in [lo, hi] (a linear congruential generator: no library randomness).
std::vector<glm::vec3> scattered(std::size_t count, glm::vec3 lo, glm::vec3 hi) {
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<float>((state >> 33) % 100000) / 100000.0f;
  };
  std::vector<glm::vec3> points(count);
  for (auto& p : points) p = lo + (hi - lo) * glm::vec3(next(), next(), next());
  return points;
}

/// The centre of a cell: the mean of its distinct vertices' positions (the test's own reading of
/// "the centre by vertex positions", independent of the clusterer's).
glm::dvec3 centre_of(GMap& map, unsigned dim, Dart cell) {
  auto pos = map.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::set<std::uint32_t> seen;
  glm::dvec3 sum(0.0);
  foreach_dart_of_cell(map, dim, cell, [&](Dart x) {
    if (seen.insert(map.cell_id(kVertex, x)).second) sum += glm::dvec3(pos[x]);
  });
  return sum / static_cast<double>(seen.size());
}

std::string nearest_point_model(const std::string& builder,
                                const std::string& extra_components = "",
                                const std::string& extra_lines = "") {
  return R"({ "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 1},
    "components": { "build": )" +
         builder + R"(, "cluster": { "type": "core.NearestPoint" } )" + extra_components + R"( },
    "lines": { "initial_geometry": ["build"], "initial_clustering": ["cluster"] )" +
         extra_lines + " } }";
}

// Every cell in exactly one cluster, that cluster's point the nearest to the cell's centre (brute
// force, in double), one cluster per point, the duplicate point (a tie) left without cells, and
// the neighbour pairs those of clusters with cells sewn across alpha_n.
void check_nearest_point_clusters(const std::string& name, const std::string& builder,
                                  std::vector<glm::vec3> points) {
  points.push_back(points[2]);        // an exact tie with point 2: the lower index wins
  points.push_back(glm::vec3(1e4f));  // nearest to nothing
  BuiltMap run = load_run(name, nearest_point_model(builder), {}, two_frames(points));
  run.engine->initialise();
  GMap& map = *run.engine->state().gmap;
  const Clusters& clusters = run.engine->state().clusters;
  const unsigned n = map.dimension();
  ASSERT_EQ(clusters.cell_dimension(), n);
  ASSERT_EQ(clusters.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_EQ(clusters.points(k).size(), 1u);
    EXPECT_EQ(clusters.points(k)[0], k);
  }
  std::size_t cells = 0;
  foreach_cell(map, n, [&](Dart x) {
    ++cells;
    const auto of = clusters.clusters_of_cell(map.cell_id(n, x));
    ASSERT_EQ(of.size(), 1u) << "cell of dart " << x;
    const glm::dvec3 c = centre_of(map, n, x);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points)
      best = std::min(best, glm::dot(glm::dvec3(p) - c, glm::dvec3(p) - c));
    const glm::dvec3 mine = glm::dvec3(points[of[0]]) - c;
    EXPECT_LE(glm::dot(mine, mine), best + 1e-5) << "cell of dart " << x;
  });
  EXPECT_EQ(clusters.cell_memberships(), cells);
  EXPECT_TRUE(clusters.cells(points.size() - 2).empty()) << "the tie goes to the lower index";
  EXPECT_TRUE(clusters.cells(points.size() - 1).empty());
  // neighbours, from the map
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
  foreach_dart(map, [&](Dart x) {
    if (map.is_free(n, x)) return;
    const auto of_a = clusters.clusters_of_cell(map.cell_id(n, x));
    const auto of_b = clusters.clusters_of_cell(map.cell_id(n, map.alpha(n, x)));
    if (of_a.empty() || of_b.empty()) return;  // reported above
    const std::uint32_t a = of_a.front(), b = of_b.front();
    if (a != b) expected.emplace(std::min(a, b), std::max(a, b));
  });
  const auto& pairs =
      std::any_cast<const PointPairs&>(run.engine->outlet("cluster", "neighbour_pairs").value);
  std::set<std::pair<std::uint32_t, std::uint32_t>> got;
  for (const auto& p : pairs) got.emplace(std::min(p.a, p.b), std::max(p.a, p.b));
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(expected.empty());
}

TEST(NearestPoint, FacesOfAQuadGridGoToTheirNearestPoint) {
  check_nearest_point_clusters(
      "nearest_quads", R"({ "type": "core.QuadGrid", "params": { "width": 7, "height": 5 } })",
      scattered(9, glm::vec3(0, 0, -0.5f), glm::vec3(7, 5, 0.5f)));
}

TEST(NearestPoint, VolumesOfAHexGridGoToTheirNearestPoint) {
  check_nearest_point_clusters(
      "nearest_hexes",
      R"({ "type": "core.HexGrid", "params": { "width": 4, "height": 3, "depth": 3, "cell_size": 0.5 } })",
      scattered(11, glm::vec3(0), glm::vec3(2, 1.5f, 1.5f)));
}

// PerCell: one cluster per point nearest to at least one cell, in point order; each cell in the
// cluster of its nearest point (brute force, in double).
TEST(PerCell, EveryCellGoesToTheClusterOfItsNearestPoint) {
  std::vector<glm::vec3> points = scattered(13, glm::vec3(0, 0, -0.5f), glm::vec3(9, 6, 0.5f));
  points.push_back(glm::vec3(1e4f));  // nearest to nothing: in no cluster
  const std::string model =
      R"({ "morphomap": 1, "packs": ["core"], "frames": {"first": 0, "last": 1},
    "components": { "build": { "type": "core.QuadGrid", "params": { "width": 9, "height": 6 } },
                    "cluster": { "type": "core.PerCell" } },
    "lines": { "initial_geometry": ["build"], "initial_clustering": ["cluster"] } })";
  BuiltMap run = load_run("per_cell", model, {}, two_frames(points));
  run.engine->initialise();
  GMap& map = *run.engine->state().gmap;
  const Clusters& clusters = run.engine->state().clusters;
  std::uint32_t previous_point = 0;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    ASSERT_EQ(clusters.points(k).size(), 1u);
    EXPECT_FALSE(clusters.cells(k).empty());
    if (k > 0) {
      EXPECT_GT(clusters.points(k)[0], previous_point) << "clusters in point order";
    }
    previous_point = clusters.points(k)[0];
    EXPECT_NE(clusters.points(k)[0], points.size() - 1);
  }
  std::size_t cells = 0;
  foreach_cell(map, 2, [&](Dart x) {
    ++cells;
    const auto of = clusters.clusters_of_cell(map.cell_id(2, x));
    ASSERT_EQ(of.size(), 1u) << "cell of dart " << x;
    const glm::dvec3 c = centre_of(map, 2, x);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points)
      best = std::min(best, glm::dot(glm::dvec3(p) - c, glm::dvec3(p) - c));
    const glm::dvec3 mine = glm::dvec3(points[clusters.points(of[0])[0]]) - c;
    EXPECT_LE(glm::dot(mine, mine), best + 1e-5) << "cell of dart " << x;
  });
  EXPECT_EQ(clusters.cell_memberships(), cells);
}

// --- CellsOfCluster ----------------------------------------------------------------------------

// One point at the centre of each quad of a 3 x 3 grid: cluster k is exactly quad k (the quad
// owning darts [8k, 8k + 8)).
std::vector<glm::vec3> quad_centres(unsigned w, unsigned h) {
  std::vector<glm::vec3> points;
  for (unsigned y = 0; y < h; ++y)
    for (unsigned x = 0; x < w; ++x) points.emplace_back(x + 0.5f, y + 0.5f, 0.0f);
  return points;
}

TEST(CellsOfCluster, SelectsTheClustersCellsOrTheCellsAroundThem) {
  const std::string grid = R"({ "type": "core.QuadGrid", "params": { "width": 3, "height": 3 } })";
  const std::string selectors = R"(,
    "faces": { "type": "core.CellsOfCluster", "params": { "cluster": 4 } },
    "edges": { "type": "core.CellsOfCluster", "params": { "cluster": 4, "dimension": 1 } },
    "corner_vertices": { "type": "core.CellsOfCluster", "params": { "cluster": 0, "dimension": 0 } })";
  BuiltMap run =
      load_run("cells_of_cluster",
               nearest_point_model(grid, selectors,
                                   R"(, "frame_updaters": ["faces", "edges", "corner_vertices"])"),
               {}, two_frames(quad_centres(3, 3)));
  ASSERT_TRUE(run.engine->step());
  GMap& map = *run.engine->state().gmap;
  const auto cells = [&](const char* instance) {
    return std::any_cast<const Cells&>(run.engine->outlet(instance, "cells").value);
  };
  const Cells faces = cells("faces");
  EXPECT_EQ(faces.dimension, 2u);
  ASSERT_EQ(faces.darts.size(), 1u);
  EXPECT_EQ(faces.darts[0] / 8, 4u);  // a dart of the middle quad
  const Cells edges = cells("edges");
  EXPECT_EQ(edges.dimension, 1u);
  EXPECT_EQ(edges.darts.size(), 4u);
  std::set<std::uint32_t> distinct;
  for (const Dart d : edges.darts) {
    distinct.insert(map.cell_id(kEdge, d));
    bool on_middle = false;
    foreach_dart_of_cell(map, kEdge, d, [&](Dart x) { on_middle = on_middle || x / 8 == 4; });
    EXPECT_TRUE(on_middle) << "edge of dart " << d;
  }
  EXPECT_EQ(distinct.size(), 4u);
  EXPECT_EQ(cells("corner_vertices").darts.size(), 4u);  // the corner quad's 4 vertices
}

TEST(CellsOfCluster, RefusesAClusterThatDoesNotExist) {
  const std::string grid = R"({ "type": "core.QuadGrid", "params": { "width": 2, "height": 2 } })";
  BuiltMap run = load_run(
      "cells_of_cluster_missing",
      nearest_point_model(
          grid, R"(, "faces": { "type": "core.CellsOfCluster", "params": { "cluster": 4 } })",
          R"(, "frame_updaters": ["faces"])"),
      {}, two_frames(quad_centres(2, 2)));
  try {
    run.engine->step();
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("cluster 4 does not exist: there are 4 clusters"));
  }
}

// --- Sew and Unsew -----------------------------------------------------------------------------

/// One pair [d, e] per interior edge of quad q of a w x h grid, e = alpha_2(d) before any change,
/// read from a grid built the same way (the builder is deterministic), as a JSON list.
std::string partners_of_quad(unsigned w, unsigned h, unsigned q) {
  const GMap grid = make_quad_grid(w, h);
  std::string pairs;
  for (Dart d = 8 * q; d < 8 * q + 8; ++d)
    if (!grid.is_free(2, d) && d < grid.alpha(0, d))
      pairs += (pairs.empty() ? "[" : ", [") + std::to_string(d) + ", " +
               std::to_string(grid.alpha(2, d)) + "]";
  return "[" + pairs + "]";
}

// Detaching the middle quad of 3 x 3 (Unsew alpha_2 of its 4 edges) gives two components, 4 more
// edges and 4 more vertices; sewing the same darts back gives the grid's counts again.
TEST(Sew, UndoesAnUnsew) {
  const std::string grid = R"({ "type": "core.QuadGrid", "params": { "width": 3, "height": 3 } })";
  const std::string modifiers = R"(,
    "select": { "type": "core.CellsOfCluster", "params": { "cluster": 4, "dimension": 1 } },
    "tear": { "type": "core.Unsew", "inputs": { "cells": "select.cells" } },
    "sew": { "type": "core.Sew", "params": { "pairs": )" +
                                partners_of_quad(3, 3, 4) + R"( } },
    "regroup": { "type": "core.UpdateClusters", "inputs": { "created": "sew.created" } })";
  BuiltMap run = load_run("sew_unsew",
                          nearest_point_model(grid, modifiers,
                                              R"(, "frame_updaters": ["select"],
                                                   "modification": ["tear", "sew"],
                                                   "modification_update": ["regroup"])"),
                          {}, two_frames(quad_centres(3, 3)));
  run.engine->initialise();
  const GMap& map = *run.engine->state().gmap;
  const std::vector<std::size_t> whole{16, 24, 9, 1};
  EXPECT_EQ(cell_counts(map), whole);
  while (run.engine->position().instance != "sew") ASSERT_TRUE(run.engine->step_component());
  EXPECT_EQ(cell_counts(map), (std::vector<std::size_t>{16 + 4, 24 + 4, 9, 2}));
  ASSERT_TRUE(run.engine->step_component());  // the sew
  EXPECT_TRUE(map.is_valid()) << map.validate().message;
  EXPECT_EQ(cell_counts(map), whole);
  const auto& created = std::any_cast<const Cells&>(run.engine->outlet("sew", "created").value);
  EXPECT_EQ(created.dimension, 1u);
  EXPECT_EQ(created.darts.size(), 4u);  // the 4 edges closed again
  EXPECT_EQ(std::any_cast<std::int64_t>(run.engine->outlet("sew", "refused").value), 0);
  // faces sewn along alpha_2 do not merge: each quad is still in its own cluster only
  const Clusters& clusters = run.engine->state().clusters;
  EXPECT_EQ(clusters.cell_memberships(), 9u);
  for (std::uint32_t q = 0; q < 9; ++q) {
    ASSERT_EQ(clusters.cells(q).size(), 1u);
    EXPECT_EQ(clusters.cells(q)[0], map.cell_id(kFace, 8 * q));
  }
}

std::string sew_model(const std::string& pairs, const std::string& on_refused) {
  return R"({ "morphomap": 1, "packs": ["core"],
    "components": { "grid": { "type": "core.QuadGrid", "params": { "width": 2, "height": 1 } },
                    "sew": { "type": "core.Sew", "params": { "pairs": [)" +
         pairs + R"(], "on_refused": ")" + on_refused + R"(" } } },
    "lines": { "initial_geometry": ["grid"], "modification": ["sew"] } })";
}

// The grid's darts are all sewn already inside: sewing one of them again is refused with the
// kernel's reason; skip mode sews the possible pair and counts the other.
TEST(Sew, RefusesWithTheKernelsReasonOrSkips) {
  const GMap grid = make_quad_grid(2, 1);
  Dart inner = kNoDart, border = kNoDart, other_border = kNoDart;
  for (Dart d = 0; d < grid.capacity(); ++d) {
    if (!grid.is_free(2, d) && inner == kNoDart) inner = d;
    if (grid.is_free(2, d) && d / 8 == 0 && border == kNoDart) border = d;
  }
  // a free dart of quad 1 whose edge has the same shape (any free dart of the other quad's border
  // edge opposite to quad 0's): sewing border edges of two quads along alpha_2 is allowed
  for (Dart d = 8; d < 16; ++d)
    if (grid.is_free(2, d) && other_border == kNoDart) other_border = d;
  std::string why;
  ASSERT_TRUE(grid.why_not_sewable(2, inner, border).has_value());
  const std::string refused = "[" + std::to_string(inner) + ", " + std::to_string(border) + "]";
  {
    BuiltMap run = load_run("sew_refused", sew_model(refused, "error"));
    try {
      run.engine->step();
      FAIL();
    } catch (const std::exception& e) {
      EXPECT_THAT(e.what(), HasSubstr(*grid.why_not_sewable(2, inner, border)));
      EXPECT_THAT(e.what(), HasSubstr("pair 0"));
    }
    EXPECT_EQ(run.engine->state().gmap->events().sews, 0u);  // nothing half-done
  }
  {
    ASSERT_FALSE(grid.why_not_sewable(2, border, other_border).has_value());
    BuiltMap run = load_run("sew_skip", sew_model(refused + ", [" + std::to_string(border) + ", " +
                                                      std::to_string(other_border) + "]",
                                                  "skip"));
    ASSERT_TRUE(run.engine->step());
    EXPECT_EQ(std::any_cast<std::int64_t>(run.engine->outlet("sew", "refused").value), 1);
    EXPECT_THAT(std::any_cast<const std::string&>(run.engine->outlet("sew", "first_refusal").value),
                HasSubstr("sew(2"));
    EXPECT_EQ(run.engine->state().gmap->events().sews, 1u);
    EXPECT_TRUE(run.engine->state().gmap->is_valid());
  }
}

// --- DeleteCells -------------------------------------------------------------------------------

// Deleting quad 4 (the middle one) of 3 x 3: exactly one face fewer, every vertex and edge kept
// (they belong to the neighbours too), the cluster of that quad left without cells, and the
// vertices around the hole reported as cut.
TEST(DeleteCells, RemovesExactlyTheCellsAskedAndKeepsTheMapValid) {
  const std::string grid = R"({ "type": "core.QuadGrid", "params": { "width": 3, "height": 3 } })";
  const std::string modifiers = R"(,
    "select": { "type": "core.CellsOfCluster", "params": { "cluster": 4 } },
    "delete": { "type": "core.DeleteCells", "inputs": { "cells": "select.cells" } },
    "regroup": { "type": "core.UpdateClusters", "inputs": { "created": "delete.created" } })";
  BuiltMap run = load_run("delete_cells",
                          nearest_point_model(grid, modifiers,
                                              R"(, "frame_updaters": ["select"],
                                                   "modification": ["delete"],
                                                   "modification_update": ["regroup"])"),
                          {}, two_frames(quad_centres(3, 3)));
  ASSERT_TRUE(run.engine->step());
  const GMap& map = *run.engine->state().gmap;
  EXPECT_TRUE(map.is_valid()) << map.validate().message;
  EXPECT_EQ(cell_counts(map), (std::vector<std::size_t>{16, 24, 8, 1}));
  EXPECT_EQ(std::any_cast<std::int64_t>(run.engine->outlet("delete", "removed").value), 1);
  const auto& created = std::any_cast<const Cells&>(run.engine->outlet("delete", "created").value);
  EXPECT_EQ(created.darts.size(), 4u);  // the hole's corners
  const Clusters& clusters = run.engine->state().clusters;
  EXPECT_TRUE(clusters.cells(4).empty());
  EXPECT_EQ(clusters.cell_memberships(), 8u);
  for (const auto& k : clusters.neighbours()) EXPECT_NE(k.a, 4u);
  // the next frame has nothing left in cluster 4 to delete
  ASSERT_TRUE(run.engine->step());
  EXPECT_EQ(std::any_cast<std::int64_t>(run.engine->outlet("delete", "removed").value), 0);
  EXPECT_EQ(cell_counts(map), (std::vector<std::size_t>{16, 24, 8, 1}));
}

// In a 3-map: the middle cube of 3 x 3 x 3 (cluster 13, one point per voxel centre) leaves a
// cavity; every face, edge and vertex stays with the 26 others (V - E + F - C = 2).
TEST(DeleteCells, RemovesAVolumeOfAHexGrid) {
  std::vector<glm::vec3> centres;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) centres.emplace_back(x + 0.5f, y + 0.5f, z + 0.5f);
  const std::string grid =
      R"({ "type": "core.HexGrid", "params": { "width": 3, "height": 3, "depth": 3 } })";
  const std::string modifiers = R"(,
    "select": { "type": "core.CellsOfCluster", "params": { "cluster": 13 } },
    "delete": { "type": "core.DeleteCells", "inputs": { "cells": "select.cells" } })";
  BuiltMap run = load_run("delete_volume",
                          nearest_point_model(grid, modifiers,
                                              R"(, "frame_updaters": ["select"],
                                                   "modification": ["delete"])"),
                          {}, two_frames(centres));
  ASSERT_TRUE(run.engine->step());
  const GMap& map = *run.engine->state().gmap;
  EXPECT_TRUE(map.is_valid()) << map.validate().message;
  EXPECT_EQ(cell_counts(map), (std::vector<std::size_t>{64, 144, 108, 26, 1}));
  const auto& created = std::any_cast<const Cells&>(run.engine->outlet("delete", "created").value);
  EXPECT_EQ(created.darts.size(), 8u);  // the cavity's corners
  EXPECT_EQ(run.engine->state().clusters.cell_memberships(), 26u);
}

// --- outlets nothing reads -----------------------------------------------------------------------

// With compute_unread_outlets off (as the run command), an outlet no inlet is wired to is not
// computed and cannot be read from the engine, unless the caller names it; a wired one is.
TEST(UnreadOutlets, AreSkippedUnlessWiredOrNamed) {
  const std::string grid = R"({ "type": "core.QuadGrid", "params": { "width": 3, "height": 3 } })";
  const std::string modifiers = R"(,
    "select": { "type": "core.CellsOfCluster", "params": { "cluster": 4, "dimension": 1 } },
    "tear": { "type": "core.Unsew", "inputs": { "cells": "select.cells" } },
    "regroup": { "type": "core.UpdateClusters", "inputs": { "created": "tear.created" } })";
  const std::string model_json =
      nearest_point_model(grid, modifiers, R"(, "frame_updaters": ["select"],
                                                "modification": ["tear"],
                                                "modification_update": ["regroup"])");
  const auto run = [&](bool compute_unread, std::vector<std::string> read) {
    const auto dir = test::temp_dir("unread_outlets");
    auto model = std::make_unique<Model>(test::write_and_load(dir, model_json, {}));
    model->motion = two_frames(quad_centres(3, 3));
    RunOptions options(dir / "out");
    options.compute_unread_outlets = compute_unread;
    options.read_outlets = std::move(read);
    auto engine = std::make_unique<Engine>(*model, options);
    while (engine->step()) {
    }
    return std::pair{std::move(model), std::move(engine)};
  };
  // the middle quad torn off a 3 x 3 grid: 12 inner edges, 4 of them gone
  const auto pairs_left = [](const Engine& engine) {
    return std::any_cast<const PointPairs&>(engine.outlet("regroup", "candidates_left").value);
  };
  {
    const auto [model, engine] = run(true, {});
    EXPECT_EQ(pairs_left(*engine).size(), 8u);
  }
  {
    const auto [model, engine] = run(false, {});
    try {
      pairs_left(*engine);
      ADD_FAILURE() << "an outlet nothing reads was readable";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find("'regroup.candidates_left'"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("read_outlets"), std::string::npos) << e.what();
    }
    // wired to regroup.created: computed and readable
    EXPECT_EQ(std::any_cast<const Cells&>(engine->outlet("tear", "created").value).dimension, 0u);
  }
  {
    const auto [model, engine] = run(false, {"regroup.candidates_left"});
    const PointPairs& left = pairs_left(*engine);
    EXPECT_EQ(left.size(), 8u);
    for (const PointPair& p : left) EXPECT_TRUE(p.a != 4 && p.b != 4) << p.a << " " << p.b;
  }
  EXPECT_THROW(run(false, {"regroup.nothing"}), std::invalid_argument);
}

}  // namespace
}  // namespace morphomap::host
