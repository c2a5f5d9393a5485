// validate() on maps broken on purpose through the low-level API: each corruption must be
// refused with the rule it breaks (validate() first runs quick whole-array checks, then searches
// rule by rule; both paths are exercised here), and repairing the map makes it valid again.
#include <gtest/gtest.h>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

// An interior dart of the quad grid: sewn by alpha_2, its alpha_0 partner too.
Dart interior_dart(const GMap& m) {
  for (Dart d = 0; d < m.capacity(); ++d)
    if (!m.is_free(2, d) && !m.is_free(2, m.alpha(0, d))) return d;
  return kNoDart;
}

TEST(Validity, BuiltGridsAreValid) {
  EXPECT_TRUE(make_quad_grid(5, 4).is_valid()) << make_quad_grid(5, 4).validate().message;
  EXPECT_TRUE(make_hex_grid(3, 2, 2).is_valid()) << make_hex_grid(3, 2, 2).validate().message;
}

TEST(Validity, OneSidedAlphaIsNotAnInvolution) {
  GMap m = make_quad_grid(3, 3);
  const Dart d = interior_dart(m);
  ASSERT_NE(d, kNoDart);
  m.alpha_array_for_building(2)[d] = d;  // the partner still points at d
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "involution") << v.message;
}

TEST(Validity, HalfUnlinkedEdgeBreaksTheCommutation) {
  GMap m = make_quad_grid(3, 3);
  const Dart d = interior_dart(m);
  ASSERT_NE(d, kNoDart);
  m.unlink(2, d);  // alpha_0(d) stays sewn: alpha_0 alpha_2 is no longer an involution
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "commutation") << v.message;
}

TEST(Validity, ADartWithAnotherVertexIdIsRefused) {
  GMap m = make_quad_grid(3, 3);
  const Dart d = interior_dart(m);
  auto& ids = m.cell_ids_for_building(kVertex);
  ids[d] = ids[m.alpha(0, d)];  // the other end of its edge
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "cell-id") << v.message;
  m.rebuild_cell_ids();
  EXPECT_TRUE(m.is_valid()) << m.validate().message;
}

TEST(Validity, TwoVerticesSharingOneIdAreRefused) {
  GMap m = make_quad_grid(3, 3);
  const Dart d = interior_dart(m);
  const Dart other = m.alpha(0, d);
  auto& ids = m.cell_ids_for_building(kVertex);
  const std::uint32_t wanted = ids[other];
  // the whole orbit of d takes the id of its neighbour vertex: consistent inside each orbit
  foreach_dart_of_cell(m, kVertex, d, [&](Dart x) { ids[x] = wanted; });
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "cell-id") << v.message;
}

TEST(Validity, AnIdNeitherUsedNorFreeIsALeak) {
  GMap m = make_quad_grid(2, 2);
  m.adopt_cell_ids(kVertex, m.cell_id_count(kVertex) + 1);
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "cell-count") << v.message;
}

// Unlinking alpha_3 over a shared face with the low-level API keeps every involution rule but
// cuts the face's four vertices in two without new ids: two orbits per id (a 3-involution mask,
// the marked-walk path of the quick check).
TEST(Validity, LowLevelUnlinkWithoutRenumberingIsRefused) {
  GMap m = make_hex_grid(2, 1, 1);
  Dart shared = kNoDart;
  for (Dart d = 0; d < 48 && shared == kNoDart; ++d)
    if (!m.is_free(3, d)) shared = d;
  ASSERT_NE(shared, kNoDart);
  std::vector<Dart> face;
  foreach_dart_of_orbit(m, shared, alpha_bit(0) | alpha_bit(1), [&](Dart x) { face.push_back(x); });
  ASSERT_EQ(face.size(), 8u);
  for (const Dart x : face) m.unlink(3, x);
  const Validity v = m.validate();
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.rule, "cell-id") << v.message;
  m.rebuild_cell_ids();
  EXPECT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(count_cells(m, kVertex), 16u);
}

}  // namespace
}  // namespace morphomap
