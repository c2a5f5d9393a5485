// Deterministic tests of the G-map kernel: sew refusals, unsew errors, cell splits and merges
// with their attribute values (checked cell by cell), merge policy errors, compact, removal, copy.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"
#include "topology_test_support.hpp"

namespace morphomap {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// --- helpers ------------------------------------------------------------------------------

/// Raw bytes of every attribute column of the map (cells of every dimension, and darts).
std::string dump_columns(const GMap& m) {
  std::ostringstream out;
  std::vector<unsigned> dims;
  for (unsigned k = 0; k <= m.dimension(); ++k) dims.push_back(k);
  dims.push_back(kDartLevel);
  for (const unsigned k : dims)
    for (const auto* c : m.columns(k)) {
      out << k << ':' << c->name() << ':' << to_string(c->merge_policy()) << ':';
      c->write(out);
    }
  return out.str();
}

test::Snapshot full_state(const GMap& m) {
  return test::snapshot(m, dump_columns(m));
}

/// The reference cell of d (sorted darts).
std::vector<Dart> cell_of(const GMap& m, unsigned dim, Dart d) {
  return test::ref_orbit(test::read_alphas(m), d, cell_mask(m.dimension(), dim));
}

/// Checks a refused sew through every entry point: the reason names the sew and contains every
/// `rule` fragment, try_sew agrees, sew throws TopologyError with the same text, and the map
/// (involutions, cell ids, attribute values) is unchanged.
void expect_refused(GMap& m, unsigned i, Dart d, Dart e, const std::vector<std::string>& rule) {
  SCOPED_TRACE("sew(" + std::to_string(i) + ", " + std::to_string(d) + ", " + std::to_string(e) +
               ")");
  const auto before = full_state(m);
  const auto why = m.why_not_sewable(i, d, e);
  ASSERT_TRUE(why.has_value()) << "the sew was not refused";
  EXPECT_THAT(*why, StartsWith("sew(" + std::to_string(i) + ", " + std::to_string(d) + ", " +
                               std::to_string(e) + "): "));
  for (const auto& fragment : rule) EXPECT_THAT(*why, HasSubstr(fragment));
  std::string reason;
  EXPECT_FALSE(m.try_sew(i, d, e, &reason));
  EXPECT_EQ(reason, *why);
  EXPECT_FALSE(m.try_sew(i, d, e));
  try {
    m.sew(i, d, e);
    ADD_FAILURE() << "sew did not throw";
  } catch (const TopologyError& ex) {
    EXPECT_EQ(std::string(ex.what()), *why);
  } catch (...) {
    ADD_FAILURE() << "sew threw something else than TopologyError";
  }
  EXPECT_TRUE(full_state(m) == before) << "a refused sew changed the map";
  EXPECT_TRUE(m.is_valid());
}

void expect_consistent(const GMap& m) {
  const auto v = m.validate();
  ASSERT_TRUE(v.ok) << v.rule << ": " << v.message;
  const auto a = test::read_alphas(m);
  ASSERT_EQ(test::ref_gmap_violation(a), "");
  for (unsigned k = 0; k <= m.dimension(); ++k) {
    const auto label = test::cell_labels(a, k);
    EXPECT_EQ(count_cells(m, k), test::count_labels(a, label)) << k << "-cells";
    if (m.has_cell_ids(k)) {
      EXPECT_EQ(m.cell_id_count(k), test::count_labels(a, label))
          << k << "-cell ids in use differ from the number of " << k << "-cells";
    }
  }
}

GMap polygons_2map(std::initializer_list<unsigned> sides) {
  GMap m(2);
  for (const unsigned k : sides) test::insert_template(m, test::polygon_template(2, k));
  return m;
}

TEST(GMap, NewDartsAreFreeFixedPoints) {
  GMap m(2);
  const Dart d = m.add_dart();
  for (unsigned i = 0; i <= 2; ++i) EXPECT_TRUE(m.is_free(i, d));
  EXPECT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 1u);
}

TEST(GMap, DimensionOutsideOneToThirtyIsRejected) {
  EXPECT_THROW(GMap(0), std::invalid_argument);
  EXPECT_THROW(GMap(kMaxDimension + 1), std::invalid_argument);
  EXPECT_NO_THROW(GMap(4));
}

TEST(GMap, SewMaskExcludesTheNeighbouringInvolutions) {
  for (unsigned n = 1; n <= 4; ++n) {
    const GMap m(n);
    for (unsigned i = 0; i <= n; ++i)
      EXPECT_EQ(m.sew_mask(i), test::ref_sew_mask(n, i)) << n << " " << i;
  }
}

// --- sew refusals ---------------------------------------------------------------------------

TEST(SewRefusal, NonIsomorphicEdgeOrbits) {
  GMap m = polygons_2map({4, 4});  // darts 0..7 and 8..15
  m.add_attribute<int>(kVertex, "v");
  m.unsew(0, 8);  // edge {8, 9} of the second quad loses its alpha_0: dart 8 is free for alpha_0
  ASSERT_TRUE(m.is_free(0, 8));
  expect_refused(m, 2, 0, 8,
                 {"not isomorphic", "alpha_0 of dart 0 is 1", "alpha_0 of dart 8 is free"});
  expect_refused(m, 2, 8, 0, {"not isomorphic", "alpha_0 of dart 8 is free"});
}

TEST(SewRefusal, NonIsomorphicFaces) {
  GMap m(3);
  test::insert_template(m, test::polygon_template(3, 4));  // darts 0..7
  test::insert_template(m, test::polygon_template(3, 3));  // darts 8..13
  m.add_attribute<float>(kFace, "f");
  expect_refused(m, 3, 0, 8, {"not isomorphic"});
  expect_refused(m, 3, 9, 3, {"not isomorphic"});
}

TEST(SewRefusal, AlreadySewnDarts) {
  GMap m = make_quad_grid(2, 1);
  // dart 2 (right edge of quad 0) is sewn to quad 1; dart 0 (bottom edge) is free
  ASSERT_FALSE(m.is_free(2, 2));
  ASSERT_TRUE(m.is_free(2, 0));
  const std::string partner = std::to_string(m.alpha(2, 2));
  expect_refused(m, 2, 2, 0, {"dart 2 is already sewn by alpha_2 (to dart " + partner + ")"});
  expect_refused(m, 2, 0, 2, {"dart 2 is already sewn by alpha_2 (to dart " + partner + ")"});
  expect_refused(m, 0, 0, 5, {"dart 0 is already sewn by alpha_0"});
  expect_refused(m, 1, 3, 9, {"dart 3 is already sewn by alpha_1"});
}

// In a valid G-map the sew orbit of a dart free for alpha_i is free for alpha_i as a whole
// (alpha_i alpha_j is an involution for |i - j| >= 2), so "already sewn" always names d or e.
TEST(SewRefusal, TheSewOrbitOfAFreeDartIsFree) {
  GMap m = make_hex_grid(2, 2, 1);
  m.unsew(2, 0);
  m.unsew(0, 100);
  for (unsigned i = 0; i <= 3; ++i)
    foreach_dart(m, [&](Dart d) {
      if (!m.is_free(i, d)) return;
      foreach_dart_of_orbit(m, d, m.sew_mask(i), [&](Dart x) { EXPECT_TRUE(m.is_free(i, x)); });
    });
}

TEST(SewRefusal, SelfSew) {
  GMap m = make_hex_grid(1, 1, 1);
  for (unsigned i = 0; i <= 3; ++i) expect_refused(m, i, 5, 5, {"itself"});
  GMap l(1);
  const Dart d = l.add_dart();
  expect_refused(l, 0, d, d, {"itself"});
}

// Sewing a quad face onto itself by alpha_3: a quarter turn is not an involution (refused), a
// half turn and a reflection are (accepted, and the result is a valid G-map).
TEST(SewRefusal, FaceSewnOntoItselfMustBeAnInvolution) {
  GMap m(3);
  const auto f = test::insert_template(m, test::polygon_template(3, 4));
  m.add_attribute<int>(kVertex, "v");
  const Dart d = f[0];
  const Dart quarter = m.alpha(1, m.alpha(0, d));
  const Dart half = m.alpha(1, m.alpha(0, quarter));
  expect_refused(m, 3, d, quarter, {"overlap", "involution"});
  GMap reflected = m;
  EXPECT_TRUE(reflected.try_sew(3, d, m.alpha(0, d)));
  expect_consistent(reflected);
  GMap turned = m;
  EXPECT_TRUE(turned.try_sew(3, d, half));
  expect_consistent(turned);
  for (const Dart x : f) EXPECT_EQ(turned.alpha(3, turned.alpha(3, x)), x);
}

TEST(SewRefusal, InvolutionOutOfRange) {
  GMap m = make_quad_grid(1, 1);
  expect_refused(m, 3, 0, 4, {"alpha_3 does not exist in a 2-map"});
  expect_refused(m, 30, 0, 4, {"alpha_30 does not exist"});
  GMap l(1);
  l.add_dart();
  l.add_dart();
  expect_refused(l, 2, 0, 1, {"alpha_2 does not exist in a 1-map"});
}

TEST(SewRefusal, DeadDarts) {
  GMap m = polygons_2map({3, 3, 4});  // darts 0..5, 6..11, 12..19
  m.add_attribute<int>(kVertex, "v");
  m.remove_connected_component(6);
  ASSERT_FALSE(m.is_alive(6));
  expect_refused(m, 2, 6, 0, {"dart 6 is not a live dart"});
  expect_refused(m, 2, 0, 7, {"dart 7 is not a live dart"});
  expect_refused(m, 2, 0, 1000, {"dart 1000 is not a live dart"});
  expect_refused(m, 2, kNoDart, 0, {"is not a live dart"});
  expect_refused(m, 1, 12, kNoDart, {"is not a live dart"});
}

// --- unsew errors ---------------------------------------------------------------------------

TEST(Unsew, FreeDartThrowsAndChangesNothing) {
  GMap m = make_hex_grid(2, 1, 1);
  m.add_attribute<int>(kFace, "f");
  const auto before = full_state(m);
  Dart boundary = kNoDart;
  foreach_boundary_dart(m, [&](Dart d) { boundary = d; });
  ASSERT_NE(boundary, kNoDart);
  try {
    m.unsew(3, boundary);
    ADD_FAILURE() << "unsew of a free dart did not throw";
  } catch (const TopologyError& ex) {
    EXPECT_THAT(ex.what(), HasSubstr("dart " + std::to_string(boundary)));
    EXPECT_THAT(ex.what(), HasSubstr("free for alpha_3"));
  }
  GMap l(1);
  const Dart d = l.add_dart();
  for (unsigned i = 0; i <= 1; ++i) EXPECT_THROW(l.unsew(i, d), TopologyError);
  EXPECT_THROW(m.unsew(4, 0), TopologyError);       // no alpha_4 in a 3-map
  EXPECT_THROW(m.unsew(0, 100000), TopologyError);  // not a dart
  EXPECT_TRUE(full_state(m) == before);
  m.remove_top_cell(0);
  EXPECT_THROW(m.unsew(0, 0), TopologyError);  // a deleted dart
}

// --- splits: every new cell carries a copy of the values of the cell it came from ----------

// Figure 1 of the paper: unsewing alpha_2 between two quads splits the vertices M of the shared
// edge into M and M', both at the position of M; the shared edge splits into two edges with the
// edge's value; everything else keeps its id and value.
TEST(Split, UnsewingAlpha2SplitsVertexIntoTwoWithTheSamePosition) {
  GMap m = make_quad_grid(2, 1);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto edge = m.add_attribute<int>(kEdge, "edge");
  auto face = m.add_attribute<int>(kFace, "face");
  int next = 100;
  foreach_cell(m, kEdge, [&](Dart d) { edge[d] = next++; });
  foreach_cell(m, kFace, [&](Dart d) { face[d] = next++; });
  const Dart shared = 2;  // right edge of quad 0, at its corner 1 = grid point (1, 0)
  ASSERT_FALSE(m.is_free(2, shared));
  const Dart other = m.alpha(2, shared);
  const Dart m_top = m.alpha(0, shared);  // grid point (1, 1)
  const std::map<Dart, std::uint32_t> ids_before = [&] {
    std::map<Dart, std::uint32_t> ids;
    foreach_dart(m, [&](Dart d) { ids[d] = m.cell_id(kVertex, d); });
    return ids;
  }();
  std::vector<glm::vec3> pos_before;
  std::vector<int> edge_before, face_before;
  foreach_dart(m, [&](Dart d) {
    pos_before.push_back(pos[d]);
    edge_before.push_back(edge[d]);
    face_before.push_back(face[d]);
  });
  ASSERT_EQ(count_cells(m, kVertex), 6u);
  ASSERT_EQ(count_cells(m, kEdge), 7u);

  m.unsew(2, shared);
  expect_consistent(m);
  EXPECT_EQ(count_cells(m, kVertex), 8u);
  EXPECT_EQ(count_cells(m, kEdge), 8u);
  EXPECT_EQ(count_cells(m, kFace), 2u);
  EXPECT_EQ(count_cells(m, 3), 2u);
  // M and M': two vertices, same position, different ids
  EXPECT_NE(m.cell_id(kVertex, shared), m.cell_id(kVertex, other));
  EXPECT_EQ(pos[shared], glm::vec3(1, 0, 0));
  EXPECT_EQ(pos[other], glm::vec3(1, 0, 0));
  EXPECT_NE(m.cell_id(kVertex, m_top), m.cell_id(kVertex, m.alpha(0, other)));
  EXPECT_EQ(pos[m_top], glm::vec3(1, 1, 0));
  EXPECT_EQ(pos[m.alpha(0, other)], glm::vec3(1, 1, 0));
  // the edge splits, both pieces with its value
  EXPECT_NE(m.cell_id(kEdge, shared), m.cell_id(kEdge, other));
  EXPECT_EQ(edge[shared], edge[other]);
  // every dart sees the value it saw before, and darts away from the edge keep their vertex id
  std::size_t k = 0;
  foreach_dart(m, [&](Dart d) {
    EXPECT_EQ(pos[d], pos_before[k]) << "dart " << d;
    EXPECT_EQ(edge[d], edge_before[k]) << "dart " << d;
    EXPECT_EQ(face[d], face_before[k]) << "dart " << d;
    ++k;
    const bool touched = same_orbit(m, d, shared, cell_mask(2, kVertex)) ||
                         same_orbit(m, d, other, cell_mask(2, kVertex)) ||
                         same_orbit(m, d, m_top, cell_mask(2, kVertex)) ||
                         same_orbit(m, d, m.alpha(0, other), cell_mask(2, kVertex));
    if (!touched) {
      EXPECT_EQ(m.cell_id(kVertex, d), ids_before.at(d)) << "dart " << d;
    }
  });
  // the copies are independent values, not aliases
  pos[other] = glm::vec3(9, 9, 9);
  EXPECT_EQ(pos[shared], glm::vec3(1, 0, 0));
  edge[other] = -1;
  EXPECT_EQ(edge[shared], edge_before[shared]);
}

// In a 2 x 2 grid the centre vertex stays one vertex when one interior edge is unsewn (it is
// still connected around through the other quads); only the boundary end of the edge splits.
TEST(Split, OnlyDisconnectedVerticesSplit) {
  GMap m = make_quad_grid(2, 2);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  const Dart d = 2;  // right edge of quad (0, 0): from grid point (1, 0) to the centre (1, 1)
  const Dart centre = m.alpha(0, d);
  ASSERT_EQ(pos[centre], glm::vec3(1, 1, 0));
  const auto centre_id = m.cell_id(kVertex, centre);
  const auto centre_size = cell_of(m, kVertex, centre).size();
  m.unsew(2, d);
  expect_consistent(m);
  EXPECT_EQ(count_cells(m, kVertex), 10u);
  EXPECT_EQ(m.cell_id(kVertex, centre), centre_id);
  EXPECT_EQ(cell_of(m, kVertex, centre).size(), centre_size);
  EXPECT_EQ(pos[centre], glm::vec3(1, 1, 0));
  EXPECT_EQ(pos[d], glm::vec3(1, 0, 0));
  EXPECT_EQ(pos[m.alpha(2, m.alpha(1, m.alpha(2, m.alpha(1, d))))], glm::vec3(1, 0, 0));
}

// Unsewing alpha_3 between two hexahedra splits the shared face, its 4 edges and 4 vertices:
// every piece keeps the value of the cell it came from.
TEST(Split, UnsewingAlpha3SplitsFaceEdgesAndVertices) {
  GMap m = make_hex_grid(2, 1, 1);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto edge = m.add_attribute<double>(kEdge, "edge");
  auto face = m.add_attribute<std::uint8_t>(kFace, "face");
  auto volume = m.add_attribute<int>(kVolume, "volume");
  double e = 0.5;
  foreach_cell(m, kEdge, [&](Dart d) { edge[d] = e += 1.0; });
  std::uint8_t f = 1;
  foreach_cell(m, kFace, [&](Dart d) { face[d] = f++; });
  int v = 7;
  foreach_cell(m, kVolume, [&](Dart d) { volume[d] = v++; });
  Dart shared = kNoDart;
  foreach_dart(m, [&](Dart d) {
    if (shared == kNoDart && !m.is_free(3, d)) shared = d;
  });
  ASSERT_NE(shared, kNoDart);
  std::vector<std::tuple<glm::vec3, double, std::uint8_t, int>> before;
  foreach_dart(m, [&](Dart d) { before.emplace_back(pos[d], edge[d], face[d], volume[d]); });
  const auto counts = cell_counts(m);
  ASSERT_EQ(counts, (std::vector<std::size_t>{12, 20, 11, 2, 1}));
  m.unsew(3, shared);
  expect_consistent(m);
  EXPECT_EQ(cell_counts(m), (std::vector<std::size_t>{16, 24, 12, 2, 2}));
  std::size_t k = 0;
  foreach_dart(m, [&](Dart d) {
    EXPECT_EQ(std::make_tuple(pos[d], edge[d], face[d], volume[d]), before[k]) << "dart " << d;
    ++k;
  });
  const Dart other = m.alpha(3, shared);
  EXPECT_EQ(other, shared);  // free now
}

// --- merges: the MergePolicy of each column decides, exactly -------------------------------

struct PolicyColumns {
  Attribute<int> first, second;
  Attribute<float> average_float;
  Attribute<glm::vec3> average_vec;
  Attribute<double> average_double;
  Attribute<std::int64_t> custom;
};

PolicyColumns add_policy_columns(GMap& m, unsigned dim) {
  PolicyColumns c;
  const std::string s = std::to_string(dim);
  c.first = m.add_attribute<int>(dim, "first" + s, MergePolicy::keep_first);
  c.second = m.add_attribute<int>(dim, "second" + s, MergePolicy::keep_second);
  c.average_float = m.add_attribute<float>(dim, "avgf" + s, MergePolicy::average);
  c.average_vec = m.add_attribute<glm::vec3>(dim, "avgv" + s, MergePolicy::average);
  c.average_double = m.add_attribute<double>(dim, "avgd" + s);
  c.average_double.column().set_merge_policy(MergePolicy::average);
  c.custom = m.add_attribute<std::int64_t>(dim, "custom" + s);
  // not commutative, so that the argument order is checked too
  c.custom.column().set_merge_function(
      [](std::int64_t& first, const std::int64_t& second) { first = first * 1000 + second; });
  EXPECT_EQ(c.custom.column().merge_policy(), MergePolicy::custom);
  return c;
}

void fill_policy_columns(GMap& m, unsigned dim, PolicyColumns& c, int base) {
  int k = base;
  foreach_cell(m, dim, [&](Dart d) {
    c.first[d] = k;
    c.second[d] = k + 1;
    c.average_float[d] = static_cast<float>(k);
    c.average_vec[d] = glm::vec3(static_cast<float>(k), 0.5f * static_cast<float>(k), -1.0f);
    c.average_double[d] = 3.0 * k;
    c.custom[d] = k;
    k += 10;
  });
}

struct PolicyValues {
  int first, second;
  float average_float;
  glm::vec3 average_vec;
  double average_double;
  std::int64_t custom;
  bool operator==(const PolicyValues&) const = default;
};

PolicyValues values_at(PolicyColumns& c, Dart d) {
  return {c.first[d],       c.second[d],         c.average_float[d],
          c.average_vec[d], c.average_double[d], c.custom[d]};
}

PolicyValues merged(const PolicyValues& a, const PolicyValues& b) {
  return {a.first,
          b.second,
          (a.average_float + b.average_float) * 0.5f,
          (a.average_vec + b.average_vec) * 0.5f,
          (a.average_double + b.average_double) * 0.5,
          a.custom * 1000 + b.custom};
}

std::ostream& operator<<(std::ostream& out, const PolicyValues& v) {
  return out << "{first " << v.first << ", second " << v.second << ", avg " << v.average_float
             << ", vec (" << v.average_vec.x << ", " << v.average_vec.y << ", " << v.average_vec.z
             << "), double " << v.average_double << ", custom " << v.custom << "}";
}

// Two separate quads sewn along an edge by alpha_2: two pairs of vertices and one pair of edges
// merge; each merged cell gets exactly the value its policy gives, every other cell is untouched.
void check_policy_merge(bool swap_arguments) {
  GMap m = polygons_2map({4, 4});  // darts 0..7 and 8..15
  auto v = add_policy_columns(m, kVertex);
  auto e = add_policy_columns(m, kEdge);
  auto f = add_policy_columns(m, kFace);
  fill_policy_columns(m, kVertex, v, 1);
  fill_policy_columns(m, kEdge, e, 3);
  fill_policy_columns(m, kFace, f, 5);
  const Dart d = swap_arguments ? 10 : 0, x = swap_arguments ? 0 : 10;
  std::map<Dart, PolicyValues> vertex_before, edge_before, face_before;
  foreach_dart(m, [&](Dart y) {
    vertex_before[y] = values_at(v, y);
    edge_before[y] = values_at(e, y);
    face_before[y] = values_at(f, y);
  });
  const auto ids = m.cell_id_count(kVertex);
  const auto edge_ids = m.cell_id_count(kEdge);
  m.sew(2, d, x);
  expect_consistent(m);
  EXPECT_EQ(m.cell_id_count(kVertex), ids - 2);
  EXPECT_EQ(m.cell_id_count(kEdge), edge_ids - 1);
  const auto vd = cell_of(m, kVertex, d), vd0 = cell_of(m, kVertex, m.alpha(0, d));
  const auto ed = cell_of(m, kEdge, d);
  foreach_dart(m, [&](Dart y) {
    if (std::count(vd.begin(), vd.end(), y)) {
      EXPECT_EQ(values_at(v, y), merged(vertex_before[d], vertex_before[x]))
          << "vertex of dart " << d;
    } else if (std::count(vd0.begin(), vd0.end(), y)) {
      EXPECT_EQ(values_at(v, y), merged(vertex_before[m.alpha(0, d)], vertex_before[m.alpha(0, x)]))
          << "vertex of dart " << m.alpha(0, d);
    } else {
      EXPECT_EQ(values_at(v, y), vertex_before[y]) << "untouched vertex of dart " << y;
    }
    if (std::count(ed.begin(), ed.end(), y)) {
      EXPECT_EQ(values_at(e, y), merged(edge_before[d], edge_before[x])) << "edge of dart " << d;
    } else {
      EXPECT_EQ(values_at(e, y), edge_before[y]) << "untouched edge of dart " << y;
    }
    EXPECT_EQ(values_at(f, y), face_before[y]) << "faces are not merged by alpha_2";
  });
  // unsewing again splits the merged cells: both pieces carry the merged value
  const auto merged_vertex = values_at(v, d);
  const auto merged_edge = values_at(e, d);
  m.unsew(2, d);
  expect_consistent(m);
  EXPECT_EQ(values_at(v, d), merged_vertex);
  EXPECT_EQ(values_at(v, x), merged_vertex);
  EXPECT_EQ(values_at(e, d), merged_edge);
  EXPECT_EQ(values_at(e, x), merged_edge);
  EXPECT_NE(m.cell_id(kVertex, d), m.cell_id(kVertex, x));
}

TEST(Merge, EveryPolicyGivesExactlyTheExpectedValue) {
  check_policy_merge(false);
}
TEST(Merge, FirstAndSecondFollowTheOrderOfTheSewArguments) {
  check_policy_merge(true);
}

// sew(3) of two hexahedra: 4 vertex pairs, 4 edge pairs and one face pair merge.
TEST(Merge, SewingTwoHexahedraMergesFaceEdgesAndVertices) {
  HexGridOptions o;
  o.width = 3;
  o.occupied = {1, 0, 1};
  GMap m = make_hex_grid(o);  // two cubes, x in [0, 1] and [2, 3]
  auto v = add_policy_columns(m, kVertex);
  auto e = add_policy_columns(m, kEdge);
  auto f = add_policy_columns(m, kFace);
  auto w = add_policy_columns(m, kVolume);
  fill_policy_columns(m, kVertex, v, 1);
  fill_policy_columns(m, kEdge, e, 2);
  fill_policy_columns(m, kFace, f, 3);
  fill_policy_columns(m, kVolume, w, 4);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  // translate the second cube onto x in [1, 2] so that positions tell which vertices meet
  foreach_cell(m, kVertex, [&](Dart d) {
    if (pos[d].x > 1.5f) pos[d].x -= 1.0f;
  });
  // the +x face of cube 0 (darts 8..15) meets the -x face of cube 1 (darts 48..55)
  Dart d = kNoDart, x = kNoDart;
  for (Dart a = 8; a < 16 && d == kNoDart; ++a)
    for (Dart b = 48; b < 56; ++b)
      if (pos[a] == pos[b] && pos[m.alpha(0, a)] == pos[m.alpha(0, b)] &&
          pos[m.alpha(0, m.alpha(1, a))] == pos[m.alpha(0, m.alpha(1, b))]) {
        d = a;
        x = b;
        break;
      }
  ASSERT_NE(d, kNoDart);
  std::map<Dart, PolicyValues> before[4];
  foreach_dart(m, [&](Dart y) {
    before[0][y] = values_at(v, y);
    before[1][y] = values_at(e, y);
    before[2][y] = values_at(f, y);
    before[3][y] = values_at(w, y);
  });
  m.sew(3, d, x);
  expect_consistent(m);
  EXPECT_EQ(cell_counts(m), (std::vector<std::size_t>{12, 20, 11, 2, 1}));
  // every pair of the face orbit: (y, alpha_3(y)) was merged at the vertex, edge and face level
  PolicyColumns* columns[3] = {&v, &e, &f};
  for (unsigned k = 0; k < 3; ++k) {
    std::set<std::uint32_t> seen;
    for (Dart y = 8; y < 16; ++y) {  // d's side: the +x face of cube 0
      if (!seen.insert(m.cell_id(k, y)).second) continue;
      EXPECT_EQ(values_at(*columns[k], y), merged(before[k][y], before[k][m.alpha(3, y)]))
          << k << "-cell of dart " << y;
    }
    EXPECT_EQ(seen.size(), k == kFace ? 1u : 4u);
  }
  // volumes are not merged by alpha_3 and keep their values
  foreach_dart(m, [&](Dart y) { EXPECT_EQ(values_at(w, y), before[3][y]); });
  // positions (keep_first): the merged vertices are where cube 0 had them
  foreach_dart_of_orbit(m, d, cell_mask(3, kFace),
                        [&](Dart y) { EXPECT_FLOAT_EQ(pos[y].x, 1.0f); });
}

// A sew can merge three cells of one dimension into one: folding edge {0, 1} of a quad onto its
// neighbour edge {2, 3} joins the vertices of darts 0, 1 (= 2) and 3. The merged cell must end
// with one id (the others released) and the values the policies document for d's and e's cells.
//
// Minimal reproduction: GMap m(2); a quad (darts 0..7) from add_dart + sew; an attribute on
// vertices; m.sew(2, 0, 2): count_cells(m, kVertex) == 2 but m.cell_id_count(kVertex) == 3, and
// validate() does not notice.
TEST(Merge, FoldMergingThreeVerticesReleasesTheirIds) {
  GMap m = polygons_2map({4});
  auto v = add_policy_columns(m, kVertex);
  fill_policy_columns(m, kVertex, v, 1);
  const PolicyValues at_d = values_at(v, 0), at_e = values_at(v, 2), at_other = values_at(v, 3);
  const auto id_of_d = m.cell_id(kVertex, 0);
  ASSERT_EQ(count_cells(m, kVertex), 4u);
  ASSERT_FALSE(m.why_not_sewable(2, 0, 2).has_value());
  m.sew(2, 0, 2);
  EXPECT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(count_cells(m, kVertex), 2u);
  EXPECT_TRUE(same_orbit(m, 0, 3, cell_mask(2, kVertex)));
  EXPECT_EQ(m.cell_id(kVertex, 0), m.cell_id(kVertex, 3));
  EXPECT_EQ(m.cell_id_count(kVertex), count_cells(m, kVertex))
      << "the ids of the vertices merged beyond the first pair are never released";
  if (m.cell_id_count(kVertex) != count_cells(m, kVertex)) {
    EXPECT_FALSE(m.validate().ok) << "validate() accepts ids in use that belong to no vertex";
  }
  // the policies' documented values for the merged cell holding d and e (MergePolicy, merge_all):
  // keep_first keeps d's cell, keep_second takes e's, average is the mean of the three, custom
  // folds merge(first, second) then merge(first, other)
  EXPECT_EQ(m.cell_id(kVertex, 0), id_of_d) << "the merged vertex keeps the id of d's vertex";
  EXPECT_EQ(v.first[0], at_d.first);
  EXPECT_EQ(v.second[0], at_e.second);
  EXPECT_NEAR(v.average_float[0],
              (at_d.average_float + at_e.average_float + at_other.average_float) / 3, 1e-5);
  const glm::vec3 mean = (at_d.average_vec + at_e.average_vec + at_other.average_vec) / 3.0f;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.average_vec[0][c], mean[c], 1e-5);
  EXPECT_NEAR(v.average_double[0],
              (at_d.average_double + at_e.average_double + at_other.average_double) / 3, 1e-6);
  EXPECT_EQ(v.custom[0], (at_d.custom * 1000 + at_e.custom) * 1000 + at_other.custom);
  // the map stays usable: unsewing splits the fold back into four vertices with the merged value
  const PolicyValues folded = values_at(v, 0);
  m.unsew(2, 0);
  EXPECT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 4u);
  foreach_dart(m, [&](Dart y) {
    if (y != 5 && y != 6) {
      EXPECT_EQ(values_at(v, y), folded) << "dart " << y;
    }
  });
}

// d and e already in one vertex that another vertex merges into: keep_first must keep the value of
// d's cell (MergePolicy: "the merged cell keeps the value of d's cell").
//
// Minimal reproduction: one hexahedron (make_hex_grid(1, 1, 1)); sew(3, 0, 1) glues its -x face
// onto itself (corners 0 and 4 become one vertex P, at (0, 0, 0)); then sew(3, 16, 23) glues the
// -y face onto itself: d = 16 and e = 23 both lie at P, and corner 1 (at (1, 0, 0)) merges into
// P. The merged vertex takes the position of corner 1, not of d's cell P.
TEST(Merge, KeepFirstKeepsTheValueOfDsCellWhenDAndEAlreadyShareIt) {
  GMap m = make_hex_grid(1, 1, 1);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto second = m.add_attribute<glm::vec3>(kVertex, "second", MergePolicy::keep_second);
  foreach_dart(m, [&](Dart d) { second[d] = pos[d]; });
  m.sew(3, 0, 1);
  expect_consistent(m);
  ASSERT_TRUE(same_orbit(m, 16, 23, cell_mask(3, kVertex)));
  const glm::vec3 at_d = pos[16], at_e = second[23];
  const auto id_of_d = m.cell_id(kVertex, 16);
  EXPECT_EQ(at_d, glm::vec3(0, 0, 0));
  const std::size_t vertices = count_cells(m, kVertex);
  m.sew(3, 16, 23);
  expect_consistent(m);
  EXPECT_EQ(count_cells(m, kVertex), vertices - 1);
  EXPECT_EQ(pos[16], at_d) << "keep_first: the merged vertex took another cell's position";
  EXPECT_EQ(second[16], at_e) << "keep_second: the merged vertex did not take e's value";
  EXPECT_EQ(m.cell_id(kVertex, 16), id_of_d) << "the merged vertex keeps the id of d's vertex";
}

// --- policy errors --------------------------------------------------------------------------

struct Label {
  int id = 0;
};

TEST(MergePolicyErrors, AverageOnANonAverageableTypeThrows) {
  GMap m = make_quad_grid(1, 1);
  auto names = m.add_attribute<std::string>(kVertex, "name");
  auto labels = m.add_attribute<Label>(kFace, "label");
  EXPECT_THROW(names.column().set_merge_policy(MergePolicy::average), std::invalid_argument);
  EXPECT_THROW(labels.column().set_merge_policy(MergePolicy::average), std::invalid_argument);
  EXPECT_EQ(names.column().merge_policy(), MergePolicy::keep_first);  // unchanged
  EXPECT_NO_THROW(names.column().set_merge_policy(MergePolicy::keep_second));
  EXPECT_EQ(names.column().merge_policy(), MergePolicy::keep_second);
  // arithmetic and glm types average
  auto p = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  EXPECT_NO_THROW(p.column().set_merge_policy(MergePolicy::average));
  auto i = m.add_attribute<int>(kEdge, "i");
  EXPECT_NO_THROW(i.column().set_merge_policy(MergePolicy::average));
}

TEST(MergePolicyErrors, CustomWithoutAFunctionThrows) {
  GMap m = make_quad_grid(1, 1);
  auto a = m.add_attribute<int>(kVertex, "a");
  EXPECT_THROW(a.column().set_merge_policy(MergePolicy::custom), std::invalid_argument);
  EXPECT_EQ(a.column().merge_policy(), MergePolicy::keep_first);
  a.column().set_merge_function([](int& x, const int& y) { x += y; });
  EXPECT_EQ(a.column().merge_policy(), MergePolicy::custom);
  a.column().set_merge_policy(MergePolicy::keep_first);
  EXPECT_NO_THROW(a.column().set_merge_policy(MergePolicy::custom));  // the function is kept
}

// The same rules must hold when the policy is given at creation: a column created with average on
// a type that cannot be averaged, or custom without a function, would silently keep the first
// value.
TEST(MergePolicyErrors, AddAttributeRejectsAPolicyTheColumnCannotApply) {
  GMap m = make_quad_grid(1, 1);
  EXPECT_THROW(m.add_attribute<std::string>(kVertex, "s", MergePolicy::average),
               std::invalid_argument);
  EXPECT_THROW(m.add_attribute<int>(kVertex, "c", MergePolicy::custom), std::invalid_argument);
}

TEST(Attributes, NamesTypesAndLevels) {
  GMap m = make_quad_grid(1, 1);
  EXPECT_THROW(m.add_attribute<int>(kVertex, kPositionAttribute), std::invalid_argument);
  EXPECT_THROW(m.attribute<float>(kVertex, kPositionAttribute), std::invalid_argument);
  EXPECT_THROW(m.attribute<int>(kVertex, "missing"), std::out_of_range);
  EXPECT_THROW(m.add_attribute<int>(3, "beyond"), std::out_of_range);
  auto d = m.add_attribute<int>(kDartLevel, kPositionAttribute);  // another level, same name
  EXPECT_TRUE(m.has_attribute(kDartLevel, kPositionAttribute));
  d[3] = 4;
  EXPECT_EQ(d[3], 4);
  EXPECT_EQ(d[2], 0);
  m.remove_attribute(kDartLevel, kPositionAttribute);
  EXPECT_FALSE(m.has_attribute(kDartLevel, kPositionAttribute));
  EXPECT_TRUE(m.has_attribute(kVertex, kPositionAttribute));
}

// --- compact, removal, copy -------------------------------------------------------------------

TEST(Compact, DartAttributesAndCellValuesMoveWithTheirDarts) {
  GMap m = make_hex_grid(3, 1, 1);
  auto serial = m.add_attribute<std::uint64_t>(kDartLevel, "serial");
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto face = m.add_attribute<int>(kFace, "face");
  int k = 0;
  foreach_cell(m, kFace, [&](Dart d) { face[d] = ++k; });
  foreach_dart(m, [&](Dart d) { serial[d] = 1000 + d; });
  m.remove_top_cell(48);            // the middle hexahedron: darts 48..95
  const Dart extra = m.add_dart();  // recycles a deleted dart
  EXPECT_FALSE(extra >= 48 + 48 || extra < 48) << "a deleted dart is recycled";
  EXPECT_EQ(serial[extra], 0u) << "a recycled dart's attribute is reset";
  serial[extra] = 7;
  m.remove_isolated_dart(extra);
  const auto old = test::read_alphas(m);
  std::map<Dart, std::tuple<std::uint64_t, glm::vec3, int>> before;
  foreach_dart(m, [&](Dart d) { before[d] = {serial[d], pos[d], face[d]}; });
  const std::size_t live = m.dart_count();
  const auto remap = m.compact();
  expect_consistent(m);
  ASSERT_EQ(remap.size(), old.size());
  EXPECT_EQ(m.capacity(), live);
  std::set<Dart> image;
  Dart next = 0;
  for (Dart d = 0; d < old.size(); ++d) {
    if (!old.alive[d]) {
      EXPECT_EQ(remap[d], kNoDart);
      continue;
    }
    EXPECT_EQ(remap[d], next++) << "live darts keep their order";
    image.insert(remap[d]);
    for (unsigned i = 0; i <= 3; ++i) EXPECT_EQ(m.alpha(i, remap[d]), remap[old.alpha[i][d]]);
    EXPECT_EQ(std::make_tuple(serial[remap[d]], pos[remap[d]], face[remap[d]]), before[d])
        << "dart " << d;
  }
  EXPECT_EQ(image.size(), live);
  for (unsigned dim = 0; dim <= 3; ++dim)
    if (m.has_cell_ids(dim)) {
      EXPECT_EQ(m.cell_id_capacity(dim), m.cell_id_count(dim));
    }
  EXPECT_EQ(cell_counts(m), (std::vector<std::size_t>{16, 24, 12, 2, 2}));
}

// Removing two quads of a 2 x 2 grid leaves two quads that meet only at the centre grid point:
// the centre vertex splits into two vertices at the same position.
TEST(RemoveTopCell, SplitsTheNeighboursCellsKeepingTheirValues) {
  GMap m = make_quad_grid(2, 2);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto face = m.add_attribute<int>(kFace, "face");
  foreach_cell(m, kFace, [&](Dart d) { face[d] = static_cast<int>(d / 8) + 1; });
  m.remove_top_cell(8);  // quad (1, 0)
  expect_consistent(m);
  EXPECT_EQ(count_cells(m, kVertex), 8u);
  m.remove_top_cell(16);  // quad (0, 1)
  expect_consistent(m);
  EXPECT_EQ(cell_counts(m), (std::vector<std::size_t>{8, 8, 2, 2}));
  std::multiset<std::tuple<float, float>> positions;
  foreach_cell(m, kVertex, [&](Dart d) { positions.emplace(pos[d].x, pos[d].y); });
  EXPECT_EQ(positions.count({1.0f, 1.0f}), 2u) << "the centre splits into two vertices";
  EXPECT_EQ(positions.size(), 8u);
  foreach_dart(m, [&](Dart d) { EXPECT_EQ(face[d], static_cast<int>(d / 8) + 1); });
  EXPECT_THROW(m.remove_top_cell(8), TopologyError);
  EXPECT_THROW(m.remove_connected_component(9), TopologyError);
  EXPECT_THROW(m.remove_isolated_dart(0), TopologyError);  // still linked
}

TEST(Copy, IsIndependentAndKeepsPoliciesAndFunctions) {
  GMap m = polygons_2map({4, 4});
  auto c = m.add_attribute<int>(kVertex, "c");
  c.column().set_merge_function([](int& a, const int& b) { a = a * 10 + b; });
  foreach_cell(m, kVertex, [&](Dart d) { c[d] = static_cast<int>(d % 7) + 1; });
  const auto before = full_state(m);
  GMap copy = m;
  EXPECT_TRUE(full_state(copy) == before);
  auto cc = copy.attribute<int>(kVertex, "c");
  const int a = cc[0], b = cc[10];
  copy.sew(2, 0, 10);
  EXPECT_EQ(cc[0], a * 10 + b) << "the custom function was copied";
  EXPECT_TRUE(full_state(m) == before) << "the original changed with its copy";
  GMap assigned(1);
  assigned = copy;
  EXPECT_TRUE(full_state(assigned) == full_state(copy));
  GMap moved = std::move(assigned);
  EXPECT_TRUE(full_state(moved) == full_state(copy));
  expect_consistent(moved);
}

}  // namespace
}  // namespace morphomap
