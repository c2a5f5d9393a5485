// Primitives as surfaces and volumes, and the polyhedral volume builder. Expected counts are the
// closed forms of each shape's combinatorics (written out per test), not recorded outputs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/primitives.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::free_darts;
using ::testing::HasSubstr;

long long euler(const GMap& m) {
  const auto components = euler_characteristics(m);
  EXPECT_EQ(components.size(), 1u);
  return components.empty() ? 0 : components[0].characteristic;
}

// Number of faces of a 2-map with k corners (2k darts per k-gon).
std::size_t faces_with_corners(const GMap& m, std::size_t k) {
  std::size_t n = 0;
  foreach_cell(m, kFace,
               [&](Dart f) { n += orbit_size(m, f, cell_mask(2, kFace)) == 2 * k ? 1 : 0; });
  return n;
}

TEST(Primitives, BoxSurface) {
  BoxOptions o;
  o.width = 3;
  o.height = 2;
  o.depth = 4;
  o.size = glm::vec3(3.0f, 1.0f, 2.0f);
  o.origin = glm::vec3(-1.0f, 0.0f, 5.0f);
  GMap m = make_box_surface(o);
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const std::size_t W = 3, H = 2, D = 4;
  // lattice points minus the interior ones; one quad per surface cell
  const std::size_t V = (W + 1) * (H + 1) * (D + 1) - (W - 1) * (H - 1) * (D - 1);
  const std::size_t F = 2 * (W * H + H * D + W * D);
  EXPECT_EQ(count_cells(m, kVertex), V);
  EXPECT_EQ(count_cells(m, kFace), F);
  EXPECT_EQ(count_cells(m, kEdge), 2 * F);  // 4 edges per quad, 2 quads per edge
  EXPECT_EQ(free_darts(m, 2), 0u);
  EXPECT_EQ(euler(m), 2);
  // every vertex on the surface of the box
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_cell(m, kVertex, [&](Dart d) {
    const glm::vec3 p = pos[d] - o.origin;
    int on_side = 0;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(p[a], -1e-6f);
      EXPECT_LE(p[a], o.size[a] + 1e-6f);
      on_side += std::abs(p[a]) < 1e-6f || std::abs(p[a] - o.size[a]) < 1e-5f ? 1 : 0;
    }
    EXPECT_GE(on_side, 1);
  });
}

TEST(Primitives, BoxVolume) {
  BoxOptions o;
  o.width = 3;
  o.height = 2;
  o.depth = 2;
  GMap m = make_box_volume(o);
  ASSERT_TRUE(m.is_valid());
  const std::size_t W = 3, H = 2, D = 2;
  EXPECT_EQ(count_cells(m, kVertex), (W + 1) * (H + 1) * (D + 1));
  EXPECT_EQ(count_cells(m, kEdge),
            W * (H + 1) * (D + 1) + (W + 1) * H * (D + 1) + (W + 1) * (H + 1) * D);
  EXPECT_EQ(count_cells(m, kFace), W * H * (D + 1) + W * (H + 1) * D + (W + 1) * H * D);
  EXPECT_EQ(count_cells(m, kVolume), W * H * D);
  EXPECT_EQ(euler(m), 1);  // a ball
}

TEST(Primitives, BarIsALongBoxAlongX) {
  BarOptions o;
  o.length = 5.0f;
  o.thickness = 0.5f;
  o.segments = 10;
  GMap s = make_bar_surface(o);
  ASSERT_TRUE(s.is_valid());
  EXPECT_EQ(count_cells(s, kFace), 2u * (10 + 1 + 10));  // 10 x 1 x 1 box
  EXPECT_EQ(free_darts(s, 2), 0u);
  EXPECT_EQ(euler(s), 2);
  auto pos = s.attribute<glm::vec3>(kVertex, kPositionAttribute);
  glm::vec3 lo(1e9f), hi(-1e9f);
  foreach_cell(s, kVertex, [&](Dart d) {
    lo = glm::min(lo, pos[d]);
    hi = glm::max(hi, pos[d]);
  });
  EXPECT_NEAR(lo.x, 0.0f, 1e-6f);
  EXPECT_NEAR(hi.x, 5.0f, 1e-5f);
  EXPECT_NEAR(lo.y, -0.25f, 1e-6f);
  EXPECT_NEAR(hi.z, 0.25f, 1e-6f);
  GMap v = make_bar_volume(o);
  ASSERT_TRUE(v.is_valid());
  EXPECT_EQ(count_cells(v, kVolume), 10u);
  EXPECT_EQ(euler(v), 1);
}

TEST(Primitives, TorusSurfaceIsClosedWithEulerZero) {
  TorusOptions o;
  o.major_segments = 12;
  o.minor_segments = 5;
  o.major_radius = 2.0f;
  o.minor_radius = 0.5f;
  GMap m = make_torus_surface(o);
  ASSERT_TRUE(m.is_valid());
  const std::size_t U = 12, V = 5;
  EXPECT_EQ(count_cells(m, kVertex), U * V);
  EXPECT_EQ(count_cells(m, kEdge), 2 * U * V);
  EXPECT_EQ(count_cells(m, kFace), U * V);
  EXPECT_EQ(faces_with_corners(m, 4), U * V);
  EXPECT_EQ(free_darts(m, 2), 0u);
  EXPECT_EQ(euler(m), 0);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_cell(m, kVertex, [&](Dart d) {
    const glm::vec3 p = pos[d];
    const float ring = std::sqrt(p.x * p.x + p.y * p.y) - 2.0f;
    EXPECT_NEAR(ring * ring + p.z * p.z, 0.25f, 1e-5f);
  });
}

TEST(Primitives, TorusVolumeIsARingOfHexahedra) {
  TorusOptions o;
  o.major_segments = 8;
  o.cross_subdivisions = 2;
  GMap m = make_torus_volume(o);
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const std::size_t U = 8, S = 2;
  EXPECT_EQ(count_cells(m, kVertex), U * (S + 1) * (S + 1));
  EXPECT_EQ(count_cells(m, kVolume), U * S * S);
  EXPECT_EQ(m.dart_count(), 48 * U * S * S);
  EXPECT_EQ(euler(m), 0);  // a solid torus
  // its boundary: 4 S quads per slice, a closed torus surface
  MeshExtraction boundary;
  boundary.rebuild(m);
  const auto& mesh = boundary.mesh();
  EXPECT_EQ(mesh.n_faces(), 4 * S * U);
  EXPECT_EQ(boundary.duplicated_vertices(), 0u);
  EXPECT_EQ(static_cast<long long>(mesh.n_vertices()) - static_cast<long long>(mesh.n_edges()) +
                static_cast<long long>(mesh.n_faces()),
            0);
}

TEST(Primitives, ConeSurface) {
  ConeOptions o;
  o.segments = 9;
  o.rings = 3;
  GMap m = make_cone_surface(o);
  ASSERT_TRUE(m.is_valid());
  const std::size_t S = 9, R = 3;
  EXPECT_EQ(count_cells(m, kVertex), R * S + 2);  // rings, apex, base centre
  EXPECT_EQ(count_cells(m, kEdge), (2 * R + 1) * S);
  EXPECT_EQ(count_cells(m, kFace), (R + 1) * S);
  EXPECT_EQ(faces_with_corners(m, 4), (R - 1) * S);
  EXPECT_EQ(faces_with_corners(m, 3), 2 * S);  // apex fan + base fan
  EXPECT_EQ(free_darts(m, 2), 0u);
  EXPECT_EQ(euler(m), 2);
}

TEST(Primitives, ConeVolumeOfPrismsAndTetrahedra) {
  ConeOptions o;
  o.segments = 6;
  o.rings = 3;
  o.height = 2.0f;
  GMap m = make_cone_volume(o);
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  const std::size_t S = 6, R = 3;
  EXPECT_EQ(count_cells(m, kVolume), S * R);
  EXPECT_EQ(count_cells(m, kVertex), R * (S + 1) + 1);  // axis + rim per level, apex
  // darts: prisms 2 x 3 + 3 x 4 corners, tetrahedra 4 x 3 corners; 2 darts per corner
  EXPECT_EQ(m.dart_count(), 2 * (S * (R - 1) * 18 + S * 12));
  EXPECT_EQ(euler(m), 1);
  // its boundary is the cone surface with the same parameters
  MeshExtraction boundary;
  boundary.rebuild(m);
  EXPECT_EQ(boundary.mesh().n_faces(), (R + 1) * S);
  EXPECT_EQ(boundary.mesh().n_vertices(), R * S + 2);
  EXPECT_EQ(boundary.duplicated_vertices(), 0u);
}

TEST(Primitives, ParametersAreChecked) {
  TorusOptions t;
  t.minor_segments = 2;
  EXPECT_THROW(make_torus_surface(t), std::invalid_argument);
  ConeOptions c;
  c.segments = 2;
  EXPECT_THROW(make_cone_volume(c), std::invalid_argument);
  BoxOptions b;
  b.depth = 0;
  EXPECT_THROW(make_box_surface(b), std::invalid_argument);
}

// --- the polyhedral builder ---------------------------------------------------------------------

// Two unit cubes side by side along x, sharing the face x = 1: vertex (i, j, k) = i + 3 (j + 2 k).
PolyhedronSoup two_cubes() {
  PolyhedronSoup soup;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        soup.add_vertex(
            glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)));
  auto id = [](unsigned i, unsigned j, unsigned k) { return i + 3 * (j + 2 * k); };
  for (unsigned x = 0; x < 2; ++x) {
    std::array<std::uint32_t, 8> c;
    for (unsigned b = 0; b < 8; ++b) c[b] = id(x + (b & 1), (b >> 1) & 1, (b >> 2) & 1);
    soup.add_hexahedron(c);
  }
  return soup;
}

TEST(PolyhedronBuilder, SharedFaceIsSewnByAlpha3) {
  GMap m = make_volume_from_polyhedra(two_cubes());
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVolume), 2u);
  EXPECT_EQ(count_cells(m, kFace), 11u);
  EXPECT_EQ(count_cells(m, kVertex), 12u);
  EXPECT_EQ(free_darts(m, 3), 2u * 48u - 2u * 8u);  // all but the shared face's darts
  // the same counts as the hexahedral grid builder
  EXPECT_EQ(cell_counts(m), cell_counts(make_hex_grid(2, 1, 1)));
}

TEST(PolyhedronBuilder, OpenPolyhedronIsRefused) {
  PolyhedronSoup soup;
  for (int i = 0; i < 4; ++i)
    soup.add_vertex(glm::vec3(static_cast<float>(i & 1), static_cast<float>(i >> 1), 0.0f));
  soup.add_vertex(glm::vec3(0.0f, 0.0f, 1.0f));
  soup.add_face({0, 1, 4});
  soup.add_face({1, 3, 4});
  soup.add_face({0, 1, 3, 2});
  soup.end_cell();
  try {
    make_volume_from_polyhedra(soup);
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("polyhedron 0 is not closed"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("lies on 1 of its faces"));
  }
}

TEST(PolyhedronBuilder, FaceOfThreePolyhedraIsRefused) {
  PolyhedronSoup soup;
  for (int i = 0; i < 6; ++i)
    soup.add_vertex(glm::vec3(static_cast<float>(i), static_cast<float>(i * i), 0.0f));
  soup.add_tetrahedron({0, 1, 2, 3});
  soup.add_tetrahedron({0, 1, 2, 4});
  soup.add_tetrahedron({0, 1, 2, 5});
  try {
    make_volume_from_polyhedra(soup);
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("is shared by 3 polyhedra"));
  }
}

TEST(PolyhedronBuilder, CubesTouchingAtACornerAreRefusedOrSplit) {
  PolyhedronSoup soup;
  // cube A on [0,1]^3, cube B on [1,2]^3: they share vertex (1, 1, 1) only
  for (int cube = 0; cube < 2; ++cube)
    for (int b = 0; b < 8; ++b) {
      const glm::vec3 p(static_cast<float>(b & 1), static_cast<float>((b >> 1) & 1),
                        static_cast<float>((b >> 2) & 1));
      if (cube == 1 && b == 0) continue;  // B's corner 0 is A's corner 7
      soup.add_vertex(p + static_cast<float>(cube));
    }
  soup.add_hexahedron({0, 1, 2, 3, 4, 5, 6, 7});
  soup.add_hexahedron({7, 8, 9, 10, 11, 12, 13, 14});
  try {
    make_volume_from_polyhedra(soup);
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("non-manifold vertex 7 (1, 1, 1)"));
  }
  VolumeBuildOptions split;
  split.split_nonmanifold_vertices = true;
  GMap m = make_volume_from_polyhedra(soup, split);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 16u);
}

// The signed volume enclosed by an exported mesh (divergence theorem over its faces): positive
// when every face's normal, by the right-hand rule, points out.
double enclosed_volume(const SurfaceMesh& mesh) {
  double volume = 0.0;
  for (const auto f : mesh.faces()) {
    std::vector<glm::dvec3> corners;
    for (const auto v : mesh.fv_range(f)) {
      const auto& p = mesh.point(v);
      corners.emplace_back(p[0], p[1], p[2]);
    }
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
      volume += glm::dot(corners[0], glm::cross(corners[i], corners[i + 1])) / 6.0;
  }
  return volume;
}

TEST(MeshExport, ClosedPiecesFaceOutward) {
  // The orientation walk starts from an arbitrary sign; closed pieces must come out outward
  // whatever the map, including the boundaries of volumes.
  TorusOptions torus;
  torus.major_radius = 2.0f;
  torus.minor_radius = 0.5f;
  const double torus_volume = 2.0 * M_PI * M_PI * 2.0 * 0.5 * 0.5;  // 2 pi^2 R r^2
  {
    MeshExtraction extraction;
    extraction.rebuild(make_torus_surface(torus));
    const double v = enclosed_volume(extraction.mesh());
    EXPECT_GT(v, 0.8 * torus_volume);  // inscribed polygons: a little less than the torus
    EXPECT_LT(v, torus_volume);
  }
  {
    // The volume torus has its own cross-section; only the sign is asserted.
    MeshExtraction extraction;
    extraction.rebuild(make_torus_volume(torus));
    EXPECT_GT(enclosed_volume(extraction.mesh()), 0.0);
  }
  BoxOptions box;
  const GMap cube = make_box_surface(box);
  MeshExtraction extraction;
  extraction.rebuild(cube);
  EXPECT_GT(enclosed_volume(extraction.mesh()), 0.0);
}

TEST(MeshExport, OpenPiecesKeepTheWalksOrientation) {
  // A flat grid has no inside: its orientation must not depend on where it is (no flip as it
  // moves, which would flicker between frames).
  QuadGridOptions near_origin, far_away;
  near_origin.width = far_away.width = 3;
  near_origin.height = far_away.height = 2;
  far_away.origin = {-50.0f, -50.0f, -10.0f};
  MeshExtraction a, b;
  a.rebuild(make_quad_grid(near_origin));
  b.rebuild(make_quad_grid(far_away));
  ASSERT_EQ(a.face_darts().size(), b.face_darts().size());
  for (std::size_t k = 0; k < a.face_darts().size(); ++k)
    EXPECT_EQ(a.face_darts()[k], b.face_darts()[k]);
}

}  // namespace
}  // namespace morphomap
