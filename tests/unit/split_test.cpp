// split_face and split_volume: validity, exact cell-count changes, and the shape of the result
// checked against positions (an independent description of which cells should appear).
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/split.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using Predicate = std::function<bool(const glm::vec3&)>;

/// The first dart of an edge p -> q whose face has every vertex satisfying `in_face`, optionally
/// inside the volume of `volume_dart`.
Dart dart_on(GMap& m, glm::vec3 p, glm::vec3 q, const Predicate& in_face,
             Dart volume_dart = kNoDart) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (Dart d = 0; d < m.capacity(); ++d) {
    if (!m.is_alive(d) || pos[d] != p || pos[m.alpha(0, d)] != q) continue;
    if (volume_dart != kNoDart && !same_orbit(m, d, volume_dart, cell_mask(m.dimension(), kVolume)))
      continue;
    bool inside = true;
    foreach_dart_of_orbit(m, d, alpha_bit(0) | alpha_bit(1),
                          [&](Dart x) { inside = inside && in_face(pos[x]); });
    if (inside) return d;
  }
  ADD_FAILURE() << "no dart on that edge and face";
  return 0;
}

std::vector<std::size_t> counts(const GMap& m) {
  return cell_counts(m);
}

TEST(SplitFace, QuadDiagonalAddsOneEdgeAndOneFace) {
  GMap m = make_quad_grid(1, 1);
  const auto before = counts(m);
  const std::size_t darts = m.dart_count();
  const Predicate any = [](const glm::vec3&) { return true; };
  const Dart d1 = dart_on(m, {0, 0, 0}, {1, 0, 0}, any);
  const Dart d2 = dart_on(m, {1, 1, 0}, {0, 1, 0}, any);
  const FaceCut cut = split_face(m, d1, d2);
  const Dart a = cut.edge.dart;
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const auto after = counts(m);
  EXPECT_EQ(m.dart_count(), darts + 4);
  EXPECT_EQ(after[kVertex], before[kVertex]);
  EXPECT_EQ(after[kEdge], before[kEdge] + 1);
  EXPECT_EQ(after[kFace], before[kFace] + 1);
  EXPECT_EQ(m.alpha(1, a), d1);
  // what it returns: the edge on d1's side, and the other of the two faces
  EXPECT_TRUE(same_orbit(m, a, d1, cell_mask(2, kFace)));
  EXPECT_TRUE(m.is_alive(cut.face.dart));
  EXPECT_FALSE(same_cell(m, cut.face, Face{d1}));
  // the new edge joins (0,0) and (1,1), and each new face is a triangle
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  EXPECT_EQ(pos[a], glm::vec3(0, 0, 0));
  EXPECT_EQ(pos[m.alpha(0, a)], glm::vec3(1, 1, 0));
  foreach_cell(m, kFace, [&](Dart f) { EXPECT_EQ(orbit_size(m, f, cell_mask(2, kFace)), 6u); });
}

TEST(SplitFace, RefusesTwoDartsAtOneVertexAndLeavesTheMapAlone) {
  GMap m = make_quad_grid(1, 1);
  const Predicate any = [](const glm::vec3&) { return true; };
  const Dart d1 = dart_on(m, {0, 0, 0}, {1, 0, 0}, any);
  const std::size_t darts = m.dart_count();
  EXPECT_THROW(split_face(m, d1, m.alpha(1, d1)), TopologyError);
  EXPECT_THROW(split_face(m, d1, d1), TopologyError);
  EXPECT_EQ(m.dart_count(), darts);
  EXPECT_TRUE(m.is_valid());
}

TEST(SplitFace, SharedFaceOfTwoHexahedraIsCutOnBothSides) {
  GMap m = make_hex_grid(2, 1, 1);
  const auto before = counts(m);
  const std::size_t darts = m.dart_count();
  const Predicate mid = [](const glm::vec3& p) { return p.x == 1.0f; };
  const Dart d1 = dart_on(m, {1, 0, 0}, {1, 1, 0}, mid);
  const Dart d2 = dart_on(m, {1, 1, 1}, {1, 0, 1}, mid);
  split_face(m, d1, d2);
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const auto after = counts(m);
  EXPECT_EQ(m.dart_count(), darts + 8);
  EXPECT_EQ(after[kVertex], before[kVertex]);
  EXPECT_EQ(after[kEdge], before[kEdge] + 1);
  EXPECT_EQ(after[kFace], before[kFace] + 1);
  EXPECT_EQ(after[kVolume], before[kVolume]);
  // both hexahedra now have 7 faces
  foreach_cell(m, kVolume, [&](Dart v) {
    std::size_t faces = 0;
    foreach_incident_cell(m, kVolume, v, kFace, [&](Dart) { ++faces; });
    EXPECT_EQ(faces, 7u);
  });
}

// A unit cube cut along the diagonal plane through edges (0,0,0)-(1,0,0) and (0,1,1)-(1,1,1):
// first the faces x = 0 and x = 1 along their diagonals, then the volume along the loop.
struct DiagonalCut {
  GMap m = make_hex_grid(1, 1, 1);
  std::vector<Dart> loop;
  DiagonalCut() {
    const Predicate x0 = [](const glm::vec3& p) { return p.x == 0.0f; };
    const Predicate x1 = [](const glm::vec3& p) { return p.x == 1.0f; };
    split_face(m, dart_on(m, {0, 0, 0}, {0, 1, 0}, x0), dart_on(m, {0, 1, 1}, {0, 0, 1}, x0));
    split_face(m, dart_on(m, {1, 0, 0}, {1, 1, 0}, x1), dart_on(m, {1, 1, 1}, {1, 0, 1}, x1));
    const Predicate any = [](const glm::vec3&) { return true; };
    loop = {dart_on(m, {0, 0, 0}, {0, 1, 1}, any), dart_on(m, {1, 0, 0}, {0, 0, 0}, any),
            dart_on(m, {1, 1, 1}, {1, 0, 0}, any), dart_on(m, {0, 1, 1}, {1, 1, 1}, any)};
  }
};

TEST(SplitVolume, DiagonalLoopCutsACubeIntoTwoPrisms) {
  DiagonalCut cut;
  GMap& m = cut.m;
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const auto before = counts(m);
  const std::size_t darts = m.dart_count();
  const VolumeCut made = split_volume(m, cut.loop);
  const Dart f = made.face.dart;
  ASSERT_TRUE(m.is_alive(made.volume.dart));
  EXPECT_FALSE(same_cell(m, Volume{f}, made.volume));  // two volumes either side
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const auto after = counts(m);
  EXPECT_EQ(m.dart_count(), darts + 16);
  EXPECT_EQ(after[kVertex], before[kVertex]);
  EXPECT_EQ(after[kEdge], before[kEdge]);
  EXPECT_EQ(after[kFace], before[kFace] + 1);
  EXPECT_EQ(after[kVolume], before[kVolume] + 1);
  EXPECT_EQ(after[4], 1u);  // still one connected component
  // the new face is a quad sewn along alpha_3 on every dart, inside the cube
  EXPECT_EQ(orbit_size(m, f, cell_mask(3, kFace)), 16u);
  foreach_dart_of_cell(m, kFace, f, [&](Dart x) { EXPECT_FALSE(m.is_free(3, x)); });
  // each piece is a triangular prism: 5 faces, 6 vertices, 9 edges
  foreach_cell(m, kVolume, [&](Dart v) {
    std::size_t faces = 0, vertices = 0, edges = 0;
    foreach_incident_cell(m, kVolume, v, kFace, [&](Dart) { ++faces; });
    foreach_incident_cell(m, kVolume, v, kVertex, [&](Dart) { ++vertices; });
    foreach_incident_cell(m, kVolume, v, kEdge, [&](Dart) { ++edges; });
    EXPECT_EQ(faces, 5u);
    EXPECT_EQ(vertices, 6u);
    EXPECT_EQ(edges, 9u);
  });
  // the cut plane is y = z: each prism lies on one side of it, and they lie on opposite sides
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::vector<int> sides;
  foreach_cell(m, kVolume, [&](Dart v) {
    int side = 0;
    foreach_dart_of_cell(m, kVolume, v, [&](Dart x) {
      const int s = pos[x].y > pos[x].z ? 1 : (pos[x].y < pos[x].z ? -1 : 0);
      if (s != 0) {
        EXPECT_TRUE(side == 0 || side == s) << "a prism crosses the cut plane";
        side = s;
      }
    });
    sides.push_back(side);
  });
  ASSERT_EQ(sides.size(), 2u);
  EXPECT_EQ(sides[0] * sides[1], -1);
}

TEST(SplitVolume, VolumeAttributeIsCopiedToTheNewVolume) {
  DiagonalCut cut;
  auto tag = cut.m.add_attribute<std::int32_t>(kVolume, "tag");
  tag[cut.loop[0]] = 7;
  const Dart f = split_volume(cut.m, cut.loop).face.dart;
  EXPECT_EQ(tag[f], 7);
  EXPECT_EQ(tag[cut.m.alpha(3, f)], 7);
  EXPECT_NE(cut.m.cell_id(kVolume, f), cut.m.cell_id(kVolume, cut.m.alpha(3, f)));
}

TEST(SplitVolume, FaceBoundaryLoopMakesASheetVolume) {
  // The loop of one face's four edges separates that face from the other five: a valid, flat
  // volume of two faces appears (the degenerate case the operation must still keep valid).
  GMap m = make_hex_grid(1, 1, 1);
  const auto before = counts(m);
  const Predicate z0 = [](const glm::vec3& p) { return p.z == 0.0f; };
  const std::vector<Dart> loop{
      dart_on(m, {0, 0, 0}, {1, 0, 0}, z0), dart_on(m, {1, 0, 0}, {1, 1, 0}, z0),
      dart_on(m, {1, 1, 0}, {0, 1, 0}, z0), dart_on(m, {0, 1, 0}, {0, 0, 0}, z0)};
  split_volume(m, loop);
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const auto after = counts(m);
  EXPECT_EQ(after[kFace], before[kFace] + 1);
  EXPECT_EQ(after[kVolume], before[kVolume] + 1);
  EXPECT_EQ(after[kEdge], before[kEdge]);
}

TEST(SplitVolume, RefusesLoopsThatDoNotQualifyAndLeavesTheMapAlone) {
  DiagonalCut cut;
  GMap& m = cut.m;
  const std::size_t darts = m.dart_count();
  // open: three of the four edges
  EXPECT_THROW(split_volume(m, std::span<const Dart>(cut.loop).first(3)), TopologyError);
  // an edge given twice
  std::vector<Dart> twice = cut.loop;
  twice.push_back(m.alpha(2, cut.loop[1]));
  EXPECT_THROW(split_volume(m, twice), TopologyError);
  // too short
  EXPECT_THROW(split_volume(m, std::span<const Dart>(cut.loop).first(1)), TopologyError);
  // not a 3-map
  GMap quad = make_quad_grid(1, 1);
  const Dart q[2] = {0, 1};
  EXPECT_THROW(split_volume(quad, q), TopologyError);
  EXPECT_EQ(m.dart_count(), darts);
  EXPECT_TRUE(m.is_valid());
}

TEST(SplitVolume, LoopOnTwoVolumesIsRefused) {
  GMap m = make_hex_grid(2, 1, 1);
  const Predicate left = [](const glm::vec3& p) { return p.x <= 1.0f; };
  const Predicate right = [](const glm::vec3& p) { return p.x >= 1.0f; };
  const std::vector<Dart> loop{dart_on(m, {0, 0, 0}, {1, 0, 0}, left),
                               dart_on(m, {2, 0, 0}, {1, 0, 0}, right)};
  EXPECT_THROW(split_volume(m, loop), TopologyError);
}

}  // namespace
}  // namespace morphomap
