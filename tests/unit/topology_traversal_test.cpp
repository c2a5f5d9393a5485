// The traversal API (orbits, cells, incidence, adjacency, boundary, Euler characteristic) against
// union-find references, and the scoped dart markers (single thread and two threads).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/cells.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/marker.hpp"
#include "morphomap/topology/traversal.hpp"
#include "topology_test_support.hpp"

namespace morphomap {
namespace {

std::vector<Dart> collect(const GMap& m, Dart d, OrbitMask mask) {
  std::vector<Dart> out;
  foreach_dart_of_orbit(m, d, mask, [&](Dart x) { out.push_back(x); });
  return out;
}

std::vector<Dart> sorted(std::vector<Dart> v) {
  std::sort(v.begin(), v.end());
  return v;
}

/// A few maps of every dimension, small enough to check every orbit of every dart.
std::vector<GMap> sample_maps() {
  std::vector<GMap> maps;
  GMap one(1);
  test::insert_template(one, test::polygon_template(1, 4, true));
  test::insert_template(one, test::polygon_template(1, 3, false));
  test::insert_template(one, test::polygon_template(1, 1, true));
  maps.push_back(std::move(one));
  GMap quads = make_quad_grid(3, 2);
  quads.unsew(2, 2);  // a slit: open paths in vertex orbits
  maps.push_back(std::move(quads));
  HexGridOptions o;
  o.width = 2;
  o.height = 2;
  o.occupied = {1, 1, 1, 0};
  GMap hexes = make_hex_grid(o);
  hexes.unsew(2, 5);
  maps.push_back(std::move(hexes));
  GMap four(4);
  const auto a = test::insert_template(four, test::polygon_template(4, 4));
  const auto b = test::insert_template(four, test::polygon_template(4, 4));
  four.sew(4, a[0], b[2]);
  four.sew(2, a[0], a[5]);
  maps.push_back(std::move(four));
  return maps;
}

// --- orbits ---------------------------------------------------------------------------------

TEST(Orbits, EveryMaskFromEveryDartMatchesTheReference) {
  for (const GMap& m : sample_maps()) {
    const unsigned n = m.dimension();
    ASSERT_TRUE(m.is_valid()) << n;
    const auto a = test::read_alphas(m);
    // all 2^(n+1) masks (0 .. n+1 involutions), plus bits beyond n that must be ignored
    for (OrbitMask mask = 0; mask < (OrbitMask{1} << (n + 1)); ++mask) {
      const auto label = test::orbit_labels(a, mask);
      for (Dart d = 0; d < m.capacity(); ++d) {
        std::vector<Dart> want;
        for (Dart x = 0; x < m.capacity(); ++x)
          if (label[x] == label[d]) want.push_back(x);
        const auto got = collect(m, d, mask);
        EXPECT_EQ(sorted(got), want) << n << "-map, mask " << mask << ", dart " << d;
        EXPECT_EQ(got.size(), want.size()) << "a dart was reported twice";
        EXPECT_EQ(sorted(collect(m, d, mask | alpha_bit(n + 1) | alpha_bit(kMaxDimension))), want);
        EXPECT_EQ(orbit_size(m, d, mask), want.size());
      }
      EXPECT_EQ(count_orbits(m, mask), test::count_labels(a, label));
    }
  }
}

TEST(Orbits, KnownSizesInTheInteriorOfGrids) {
  const GMap q = make_quad_grid(3, 3);
  const Dart c = 8 * 4;  // centre quad (1, 1), dart 0 at its corner (1, 1)
  EXPECT_EQ(orbit_size(q, c, 0), 1u);
  EXPECT_EQ(orbit_size(q, c, alpha_bit(0)), 2u);
  EXPECT_EQ(orbit_size(q, c, alpha_bit(2)), 2u);
  EXPECT_EQ(orbit_size(q, c, cell_mask(2, kFace)), 8u);
  EXPECT_EQ(orbit_size(q, c, cell_mask(2, kEdge)), 4u);
  EXPECT_EQ(orbit_size(q, c, cell_mask(2, kVertex)), 8u);
  EXPECT_EQ(orbit_size(q, c, all_alphas(2)), 72u);
  EXPECT_EQ(orbit_size(q, 0, cell_mask(2, kVertex)), 2u);  // a corner of the grid: a path
  const GMap h = make_hex_grid(3, 3, 3);
  const Dart v = 48 * 13;  // centre hexahedron, dart 0 at its corner (1, 1, 1)
  EXPECT_EQ(orbit_size(h, v, cell_mask(3, kVolume)), 48u);
  EXPECT_EQ(orbit_size(h, v, cell_mask(3, kFace)), 16u);
  EXPECT_EQ(orbit_size(h, v, cell_mask(3, kEdge)), 16u);
  EXPECT_EQ(orbit_size(h, v, cell_mask(3, kVertex)), 48u);
  EXPECT_EQ(orbit_size(h, v, alpha_bit(1) | alpha_bit(2)), 6u);
}

TEST(Cells, ForeachCellGivesTheSmallestDartOfEachOrbitInOrder) {
  for (GMap& m : sample_maps()) {
    m.remove_connected_component(m.capacity() - 1);  // holes in the dart range
    const unsigned n = m.dimension();
    const auto a = test::read_alphas(m);
    for (unsigned dim = 0; dim <= n + 1; ++dim) {
      const auto label = test::cell_labels(a, dim);
      std::vector<Dart> want, got;
      for (Dart d = 0; d < a.size(); ++d)
        if (a.alive[d] && label[d] == d) want.push_back(d);
      foreach_cell(m, dim, [&](Dart d) { got.push_back(d); });
      EXPECT_EQ(got, want) << n << "-map, " << dim << "-cells";
      EXPECT_EQ(count_cells(m, dim), want.size());
      // foreach_dart_of_cell is the orbit of the cell mask
      for (const Dart d : want) {
        std::vector<Dart> cell;
        foreach_dart_of_cell(m, dim, d, [&](Dart x) { cell.push_back(x); });
        std::vector<Dart> ref;
        for (Dart x = 0; x < a.size(); ++x)
          if (a.alive[x] && label[x] == d) ref.push_back(x);
        EXPECT_EQ(sorted(cell), ref);
      }
    }
  }
}

// A callback returning false stops every traversal at once.
TEST(Traversal, ReturningFalseStopsEarly) {
  const GMap h = make_hex_grid(2, 2, 2);
  const Dart d = 48 * 7;  // the hexahedron at the far corner
  auto stop_after = [](std::size_t k, std::size_t& calls) {
    return [k, &calls](Dart) { return ++calls < k; };
  };
  struct Case {
    OrbitMask mask;
    std::size_t size;
  };
  for (const auto& [mask, size] :
       {Case{0, 1}, Case{alpha_bit(1), 2}, Case{alpha_bit(0) | alpha_bit(1), 8},
        Case{cell_mask(3, kVolume), 48}, Case{cell_mask(3, kVertex), 48},
        Case{all_alphas(3), 384}}) {
    for (std::size_t k = 1; k <= size; k += std::max<std::size_t>(1, size / 5)) {
      std::size_t calls = 0;
      foreach_dart_of_orbit(h, d, mask, stop_after(k, calls));
      EXPECT_EQ(calls, k) << "mask " << mask;
    }
  }
  // a path (a corner of a quad grid, alpha_1 alpha_2): stop on either walk direction
  const GMap q = make_quad_grid(2, 2);
  for (const Dart start : {Dart{0}, Dart{7}, Dart{2}}) {
    const std::size_t size = orbit_size(q, start, cell_mask(2, kVertex));
    for (std::size_t k = 1; k <= size; ++k) {
      std::size_t calls = 0;
      foreach_dart_of_orbit(q, start, cell_mask(2, kVertex), stop_after(k, calls));
      EXPECT_EQ(calls, k) << "vertex of dart " << start;
    }
  }
  std::size_t calls = 0;
  foreach_cell(h, kVertex, stop_after(3, calls));
  EXPECT_EQ(calls, 3u);
  calls = 0;
  foreach_orbit(h, alpha_bit(0), stop_after(5, calls));
  EXPECT_EQ(calls, 5u);
  calls = 0;
  foreach_dart(h, stop_after(7, calls));
  EXPECT_EQ(calls, 7u);
  calls = 0;
  foreach_incident_cell(h, kVolume, d, kVertex, stop_after(2, calls));
  EXPECT_EQ(calls, 2u);
  calls = 0;
  foreach_adjacent_cell(h, kVolume, d, kVertex, stop_after(2, calls));
  EXPECT_EQ(calls, 2u);
  calls = 0;
  foreach_boundary_dart(h, stop_after(4, calls));
  EXPECT_EQ(calls, 4u);
  // and the full traversals are intact afterwards (no marks or scratch left behind)
  EXPECT_EQ(orbit_size(h, d, all_alphas(3)), 384u);
  EXPECT_EQ(count_cells(h, kVertex), 27u);
}

// --- incidence and adjacency -------------------------------------------------------------

/// The cells (by reference label) reported by foreach_incident_cell, each dart checked to lie in
/// the from-cell and each cell counted once.
struct Reported {
  std::set<Dart> cells;
  std::size_t calls = 0;
  bool inside = true;
};

Reported incident(const GMap& m, const std::vector<std::vector<Dart>>& label, unsigned from, Dart d,
                  unsigned to) {
  Reported r;
  foreach_incident_cell(m, from, d, to, [&](Dart x) {
    ++r.calls;
    r.cells.insert(label[to][x]);
    r.inside &= label[from][x] == label[from][d];
  });
  return r;
}

Reported adjacent(const GMap& m, const std::vector<std::vector<Dart>>& label, unsigned dim, Dart d,
                  unsigned through) {
  Reported r;
  foreach_adjacent_cell(m, dim, d, through, [&](Dart x) {
    ++r.calls;
    r.cells.insert(label[dim][x]);
    r.inside &= label[dim][x] != label[dim][d];
  });
  return r;
}

std::vector<std::vector<Dart>> all_labels(const GMap& m) {
  const auto a = test::read_alphas(m);
  std::vector<std::vector<Dart>> label;
  for (unsigned k = 0; k <= m.dimension() + 1; ++k) label.push_back(test::cell_labels(a, k));
  return label;
}

TEST(Incidence, InteriorOfAQuadGrid) {
  const GMap m = make_quad_grid(3, 3);
  const auto label = all_labels(m);
  const Dart v = 8 * 4;  // grid point (1, 1), interior
  auto expect_count = [&](const Reported& r, std::size_t n, const char* what) {
    EXPECT_EQ(r.cells.size(), n) << what;
    EXPECT_EQ(r.calls, n) << what << ": a cell was reported twice";
    EXPECT_TRUE(r.inside) << what;
  };
  expect_count(incident(m, label, kVertex, v, kFace), 4, "faces around an interior vertex");
  expect_count(incident(m, label, kVertex, v, kEdge), 4, "edges around an interior vertex");
  expect_count(incident(m, label, kFace, v, kVertex), 4, "vertices of a quad");
  expect_count(incident(m, label, kFace, v, kEdge), 4, "edges of a quad");
  expect_count(adjacent(m, label, kFace, v, kEdge), 4,
               "quads sharing an edge with the centre quad");
  expect_count(adjacent(m, label, kFace, v, kVertex), 8,
               "quads sharing a vertex with the centre quad");
  expect_count(adjacent(m, label, kVertex, v, kEdge), 4, "vertices joined by an edge");
  expect_count(adjacent(m, label, kVertex, v, kFace), 8, "vertices sharing a quad");
  expect_count(adjacent(m, label, kFace, 0, kEdge), 2, "a corner quad");
  expect_count(adjacent(m, label, kFace, 0, kVertex), 3, "a corner quad");
}

TEST(Incidence, InteriorOfAHexGrid) {
  const GMap m = make_hex_grid(3, 3, 3);
  const auto label = all_labels(m);
  const Dart h = 48 * 13;  // the centre hexahedron; dart 0 at its corner (1, 1, 1)
  auto expect_count = [&](const Reported& r, std::size_t n, const char* what) {
    EXPECT_EQ(r.cells.size(), n) << what;
    EXPECT_EQ(r.calls, n) << what << ": a cell was reported twice";
    EXPECT_TRUE(r.inside) << what;
  };
  expect_count(adjacent(m, label, kVolume, h, kFace), 6, "hexahedra sharing a face");
  expect_count(adjacent(m, label, kVolume, h, kEdge), 18, "hexahedra sharing an edge");
  expect_count(adjacent(m, label, kVolume, h, kVertex), 26, "hexahedra sharing a vertex");
  expect_count(incident(m, label, kVolume, h, kVertex), 8, "vertices of a hexahedron");
  expect_count(incident(m, label, kVolume, h, kEdge), 12, "edges of a hexahedron");
  expect_count(incident(m, label, kVolume, h, kFace), 6, "faces of a hexahedron");
  expect_count(incident(m, label, kVertex, h, kVolume), 8, "hexahedra around an interior vertex");
  expect_count(incident(m, label, kVertex, h, kFace), 12, "faces around an interior vertex");
  expect_count(incident(m, label, kVertex, h, kEdge), 6, "edges around an interior vertex");
  expect_count(adjacent(m, label, kVertex, h, kEdge), 6, "vertices joined by an edge");
  expect_count(incident(m, label, kFace, h, kVolume), 2, "hexahedra of an interior face");
  expect_count(incident(m, label, kEdge, h, kVolume), 4, "hexahedra around an interior edge");
}

// Every cell of small maps, every pair of dimensions, against the reference.
TEST(Incidence, EveryCellAndDimensionPairMatchesTheReference) {
  for (const GMap& m : sample_maps()) {
    const unsigned n = m.dimension();
    const auto label = all_labels(m);
    for (unsigned from = 0; from <= n + 1; ++from)
      foreach_cell(m, from, [&](Dart d) {
        for (unsigned to = 0; to <= n; ++to) {
          if (to == from) continue;
          std::set<Dart> want;
          for (Dart x = 0; x < m.capacity(); ++x)
            if (label[from][x] == label[from][d]) want.insert(label[to][x]);
          const auto r = incident(m, label, from, d, to);
          EXPECT_EQ(r.cells, want)
              << n << "-map: " << to << "-cells of the " << from << "-cell of " << d;
          EXPECT_EQ(r.calls, want.size());
          EXPECT_TRUE(r.inside);
        }
        if (from > n) return;
        for (unsigned through = 0; through <= n; ++through) {
          if (through == from) continue;
          std::set<Dart> shared, want;
          for (Dart x = 0; x < m.capacity(); ++x)
            if (label[from][x] == label[from][d]) shared.insert(label[through][x]);
          for (Dart x = 0; x < m.capacity(); ++x)
            if (shared.count(label[through][x]) && label[from][x] != label[from][d])
              want.insert(label[from][x]);
          const auto r = adjacent(m, label, from, d, through);
          EXPECT_EQ(r.cells, want) << n << "-map: " << from << "-cells adjacent to " << d
                                   << " through " << through << "-cells";
          EXPECT_EQ(r.calls, want.size());
          EXPECT_TRUE(r.inside) << "the cell itself was reported";
        }
      });
  }
}

TEST(Boundary, DartsFreeForAlphaN) {
  for (auto [w, h] : {std::pair{1u, 1u}, {4u, 3u}}) {
    const GMap m = make_quad_grid(w, h);
    std::vector<Dart> got;
    foreach_boundary_dart(m, [&](Dart d) { got.push_back(d); });
    EXPECT_EQ(got.size(), 2u * (2 * w + 2 * h));
    for (const Dart d : got) EXPECT_TRUE(m.is_free(2, d));
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    std::size_t others = 0;
    foreach_boundary_dart(
        m, [&](Dart) { ++others; }, 0);
    foreach_boundary_dart(
        m, [&](Dart) { ++others; }, 1);
    EXPECT_EQ(others, 0u);
  }
  const GMap m = make_hex_grid(3, 2, 2);
  std::size_t boundary = 0;
  foreach_boundary_dart(m, [&](Dart) { ++boundary; });
  EXPECT_EQ(boundary, 8u * 2 * (3 * 2 + 2 * 2 + 3 * 2));
}

// --- Euler characteristic ----------------------------------------------------------------------

TEST(Euler, TwoSeparateGridsAreTwoDiscs) {
  GMap m(2);
  const auto first = test::insert_template(m, test::template_of(make_quad_grid(3, 2)));
  const auto second = test::insert_template(m, test::template_of(make_quad_grid(2, 2)));
  ASSERT_TRUE(m.is_valid());
  const auto euler = euler_characteristics(m);
  ASSERT_EQ(euler.size(), 2u);
  EXPECT_EQ(euler[0].dart, first[0]);
  EXPECT_EQ(euler[1].dart, second[0]);
  EXPECT_EQ(euler[0].cells, (std::vector<std::size_t>{12, 17, 6}));
  EXPECT_EQ(euler[1].cells, (std::vector<std::size_t>{9, 12, 4}));
  EXPECT_EQ(euler[0].characteristic, 1);
  EXPECT_EQ(euler[1].characteristic, 1);
  EXPECT_EQ(cell_counts(m), (std::vector<std::size_t>{21, 29, 10, 2}));
}

TEST(Euler, SurfaceOfAHexahedronIsASphere) {
  test::Template t = test::template_of(make_hex_grid(1, 1, 1));
  t.n = 2;
  t.alpha.resize(3);  // drop alpha_3: the boundary surface
  GMap m(2);
  test::insert_template(m, t);
  ASSERT_TRUE(m.is_valid());
  const auto euler = euler_characteristics(m);
  ASSERT_EQ(euler.size(), 1u);
  EXPECT_EQ(euler[0].cells, (std::vector<std::size_t>{8, 12, 6}));
  EXPECT_EQ(euler[0].characteristic, 2);
}

TEST(Euler, SolidsOfAHexGrid) {
  HexGridOptions o;
  o.width = o.height = o.depth = 3;
  o.occupied.assign(27, 1);
  o.occupied[13] = 0;  // a cube with a cavity: chi = 2
  const GMap hollow = make_hex_grid(o);
  ASSERT_TRUE(hollow.is_valid());
  const auto e = euler_characteristics(hollow);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].cells, (std::vector<std::size_t>{64, 144, 108, 26}));
  EXPECT_EQ(e[0].characteristic, 2);
  HexGridOptions two;
  two.width = 3;
  two.occupied = {1, 0, 1};
  const auto e2 = euler_characteristics(make_hex_grid(two));
  ASSERT_EQ(e2.size(), 2u);
  for (const auto& c : e2) EXPECT_EQ(c.characteristic, 1);
}

// A W x H quad grid whose opposite borders are sewn by alpha_2 is a torus: V = W H, E = 2 W H,
// F = W H, chi = 0. The merged vertices keep the position of the first side (x = 0 and y = 0).
TEST(Euler, QuadGridSewnIntoATorus) {
  const unsigned W = 4, H = 3;
  GMap m = make_quad_grid(W, H);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto quad = [&](unsigned x, unsigned y) { return static_cast<Dart>(8 * (y * W + x)); };
  for (unsigned y = 0; y < H; ++y) {
    // left edge of quad (0, y): dart 7 at (0, y); right edge of quad (W-1, y): dart 2 at (W, y)
    m.sew(2, quad(0, y) + 7, quad(W - 1, y) + 2);
    ASSERT_TRUE(m.is_valid()) << m.validate().message;
  }
  for (unsigned x = 0; x < W; ++x) {
    // bottom edge of quad (x, 0): dart 0 at (x, 0); top edge of quad (x, H-1): dart 5 at (x, H)
    m.sew(2, quad(x, 0) + 0, quad(x, H - 1) + 5);
    ASSERT_TRUE(m.is_valid()) << m.validate().message;
  }
  const auto euler = euler_characteristics(m);
  ASSERT_EQ(euler.size(), 1u);
  EXPECT_EQ(euler[0].cells, (std::vector<std::size_t>{W * H, 2 * W * H, W * H}));
  EXPECT_EQ(euler[0].characteristic, 0);
  std::size_t boundary = 0;
  foreach_boundary_dart(m, [&](Dart) { ++boundary; });
  EXPECT_EQ(boundary, 0u);
  EXPECT_EQ(m.cell_id_count(kVertex), W * H);
  std::set<std::pair<float, float>> positions;
  foreach_cell(m, kVertex, [&](Dart d) { positions.emplace(pos[d].x, pos[d].y); });
  std::set<std::pair<float, float>> want;
  for (unsigned x = 0; x < W; ++x)
    for (unsigned y = 0; y < H; ++y) want.emplace(static_cast<float>(x), static_cast<float>(y));
  EXPECT_EQ(positions, want);
  // each vertex of the torus has 4 faces and 4 edges around it
  const auto label = all_labels(m);
  foreach_cell(m, kVertex, [&](Dart v) {
    EXPECT_EQ(incident(m, label, kVertex, v, kFace).cells.size(), 4u);
    EXPECT_EQ(incident(m, label, kVertex, v, kEdge).cells.size(), 4u);
  });
}

// --- markers ---------------------------------------------------------------------------------

std::size_t marked_count(const GMap& m, std::size_t beyond = 0) {
  DartMarker probe(m);
  std::size_t n = 0;
  for (Dart d = 0; d < m.capacity() + beyond; ++d) n += probe.is_marked(d);
  return n;
}

TEST(Markers, AScopedMarkerLeavesNothingMarkedForTheNextOne) {
  GMap m = make_hex_grid(4, 4, 4);  // 3072 darts: both the "few marks" and the "many marks" paths
  for (const std::size_t count :
       {std::size_t{1}, std::size_t{10}, std::size_t{200}, m.capacity()}) {
    {
      DartMarker marker(m);
      for (Dart d = 0; d < count; ++d) marker.mark(static_cast<Dart>((d * 7919) % m.capacity()));
      EXPECT_TRUE(marker.is_marked(0));
    }
    EXPECT_EQ(marked_count(m), 0u) << count << " marks leaked";
  }
  {
    DartMarker marker(m);
    marker.mark_orbit(100, cell_mask(3, kVolume));
    std::size_t n = 0;
    for (Dart d = 0; d < m.capacity(); ++d) n += marker.is_marked(d);
    EXPECT_EQ(n, 48u);
    marker.unmark(100);
    EXPECT_FALSE(marker.is_marked(100));
    marker.clear();
    EXPECT_FALSE(marker.is_marked(101));
  }
  EXPECT_EQ(marked_count(m), 0u);
}

TEST(Markers, NestedMarkersAreIndependent) {
  const GMap m = make_hex_grid(2, 2, 2);
  DartMarker outer(m);
  for (Dart d = 0; d < m.capacity(); d += 2) outer.mark(d);
  {
    DartMarker inner(m);
    for (Dart d = 0; d < m.capacity(); ++d) EXPECT_FALSE(inner.is_marked(d));
    for (Dart d = 1; d < m.capacity(); d += 2) inner.mark(d);
    for (Dart d = 0; d < m.capacity(); ++d) EXPECT_EQ(outer.is_marked(d), d % 2 == 0);
  }
  {
    DartMarker again(m);  // reuses the inner marker's storage
    for (Dart d = 0; d < m.capacity(); ++d) EXPECT_FALSE(again.is_marked(d)) << d;
  }
  for (Dart d = 0; d < m.capacity(); ++d) EXPECT_EQ(outer.is_marked(d), d % 2 == 0);
}

TEST(Markers, MarksOnDartsAddedAfterTheMarkerAreReleasedToo) {
  GMap m = make_quad_grid(2, 2);
  const std::size_t before = m.capacity();
  {
    DartMarker marker(m);
    for (int k = 0; k < 500; ++k) marker.mark(m.add_dart());
    EXPECT_TRUE(marker.is_marked(static_cast<Dart>(before)));
  }
  EXPECT_EQ(marked_count(m, 64), 0u);
  {
    DartMarker marker(m);
    marker.mark(static_cast<Dart>(m.capacity() - 1));
  }
  EXPECT_EQ(marked_count(m, 64), 0u);
}

TEST(Markers, TraversalsStoppedEarlyLeaveNoMarks) {
  const GMap m = make_hex_grid(3, 3, 3);
  for (int k = 0; k < 3; ++k) {
    std::size_t calls = 0;
    foreach_dart_of_orbit(m, 5, all_alphas(3), [&](Dart) { return ++calls < 100; });
    foreach_incident_cell(m, kVolume, 48 * 13, kVertex, [&](Dart) { return false; });
    foreach_adjacent_cell(m, kVolume, 48 * 13, kFace, [&](Dart) { return false; });
    EXPECT_EQ(marked_count(m), 0u);
  }
  EXPECT_EQ(orbit_size(m, 5, all_alphas(3)), m.capacity());
}

/// What one traversal pass finds, by means of its own markers.
std::vector<std::size_t> traverse(const GMap& m) {
  std::vector<std::size_t> out;
  const unsigned n = m.dimension();
  for (unsigned dim = 0; dim <= n + 1; ++dim) {
    DartMarker seen(m);
    std::size_t cells = 0;
    for (Dart d = 0; d < m.capacity(); ++d) {
      if (seen.is_marked(d)) continue;
      ++cells;
      seen.mark_orbit(d, cell_mask(n, dim));
    }
    out.push_back(cells);
    out.push_back(count_cells(m, dim));
  }
  std::size_t incidences = 0;
  for (Dart d = 0; d < m.capacity(); d += 997)
    foreach_adjacent_cell(m, kVolume, d, kVertex, [&](Dart) { ++incidences; });
  out.push_back(incidences);
  const auto euler = euler_characteristics(m);
  out.push_back(euler.size());
  return out;
}

TEST(Markers, TwoThreadsTraversingOneConstGridAgreeWithSequentialRuns) {
  const GMap grid = make_hex_grid(10, 10, 10);  // 48000 darts
  const auto expected = traverse(grid);
  ASSERT_EQ(expected[0], 11u * 11 * 11);
  ASSERT_EQ(expected[6], 1000u);
  std::vector<std::size_t> a[3], b[3];
  std::thread t1([&] {
    for (auto& r : a) r = traverse(grid);
  });
  std::thread t2([&] {
    for (auto& r : b) r = traverse(grid);
  });
  t1.join();
  t2.join();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k], expected) << "thread 1, pass " << k;
    EXPECT_EQ(b[k], expected) << "thread 2, pass " << k;
  }
  EXPECT_EQ(marked_count(grid), 0u);
}

}  // namespace
}  // namespace morphomap

namespace morphomap {
namespace {

TEST(TypedCells, WalkTheSameCellsAsTheRunTimeForm) {
  const GMap m = make_quad_grid(4, 3);
  std::vector<Dart> typed, plain;
  foreach_cell<Face>(m, [&](Face f) { typed.push_back(f.dart); });
  foreach_cell(m, kFace, [&](Dart d) { plain.push_back(d); });
  EXPECT_EQ(typed, plain);
  EXPECT_EQ(count<Vertex>(m), 20u);
  EXPECT_EQ(count<Edge>(m), 31u);
  EXPECT_EQ(count<Face>(m), 12u);
  foreach_cell<Face>(m, [&](Face f) {
    std::size_t corners = 0;
    foreach_incident<Vertex>(m, f, [&](Vertex) { ++corners; });
    EXPECT_EQ(corners, 4u);
  });
  std::size_t visited = 0;  // a bool result stops the walk
  foreach_cell<Vertex>(m, [&](Vertex) { return ++visited < 3; });
  EXPECT_EQ(visited, 3u);
  const AnyCell any = Face{plain[0]};
  EXPECT_EQ(any.dimension, kFace);
  EXPECT_TRUE(same_cell(m, Face{plain[0]}, Face{m.alpha(0, plain[0])}));
  EXPECT_FALSE(same_cell(m, Face{plain[0]}, Face{plain[1]}));
}

}  // namespace
}  // namespace morphomap
