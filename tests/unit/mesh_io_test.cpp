// Mesh files and OpenMesh meshes into 2-maps, maps back into meshes and files, and voxelization.
// Expected counts come from the shapes (a cube has 8 vertices, 12 edges, 6 faces), not from runs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <tuple>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/primitives.hpp"
#include "morphomap/geometry/voxelizer.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::free_darts;
using test::TempDir;
using ::testing::HasSubstr;

// Unit cube, vertex i at (i & 1, (i >> 1) & 1, (i >> 2) & 1); faces -x +x -y +y -z +z, outward.
constexpr int kCubeFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
constexpr int kCubeColors[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                   {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};

std::string cube_vertices(const char* prefix) {
  std::string out;
  for (int i = 0; i < 8; ++i)
    out += prefix + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
           std::to_string((i >> 2) & 1) + "\n";
  return out;
}

// "a b c d" from face corners, counting from `base` (OBJ counts from 1).
std::string corners(const int (&f)[4], int base) {
  std::string out;
  for (int k = 0; k < 4; ++k) {
    if (k) out += ' ';
    out += std::to_string(f[k] + base);
  }
  return out;
}

std::string cube_obj() {
  std::string out = cube_vertices("v ");
  for (const auto& f : kCubeFaces) out += "f " + corners(f, 1) + "\n";
  return out;
}

std::string cube_off() {
  std::string out = "OFF\n8 6 12\n" + cube_vertices("");
  for (const auto& f : kCubeFaces) out += "4 " + corners(f, 0) + "\n";
  return out;
}

std::string cube_ply_with_colors() {
  std::string out =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "element face 6\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar "
      "green\n"
      "property uchar blue\nend_header\n" +
      cube_vertices("");
  for (int k = 0; k < 6; ++k) {
    out += "4 " + corners(kCubeFaces[k], 0);
    for (int c : kCubeColors[k]) {
      out += ' ';
      out += std::to_string(c);
    }
    out += '\n';
  }
  return out;
}

// Tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1) as ASCII STL: 12 corners in the file, 4 vertices.
std::string tetrahedron_stl() {
  const char* v[4] = {"0 0 0", "1 0 0", "0 1 0", "0 0 1"};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  std::string out = "solid tet\n";
  for (const auto& f : faces) {
    out += "facet normal 0 0 0\nouter loop\n";
    for (int k : f) out += "vertex " + std::string(v[k]) + "\n";
    out += "endloop\nendfacet\n";
  }
  return out + "endsolid tet\n";
}

// Three unit quads in a row along x: an open strip.
std::string quad_strip_obj() {
  std::string out;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) out += "v " + std::to_string(x) + " " + std::to_string(y) + " 0\n";
  for (int x = 0; x < 3; ++x)
    out += "f " + std::to_string(x + 1) + " " + std::to_string(x + 2) + " " +
           std::to_string(x + 6) + " " + std::to_string(x + 5) + "\n";
  return out;
}

void expect_cube(const GMap& m) {
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  EXPECT_EQ(m.dimension(), 2u);
  EXPECT_EQ(m.dart_count(), 48u);  // 6 quads x 8 darts
  EXPECT_EQ(count_cells(m, kVertex), 8u);
  EXPECT_EQ(count_cells(m, kEdge), 12u);
  EXPECT_EQ(count_cells(m, kFace), 6u);
  EXPECT_EQ(free_darts(m, 2), 0u);
  const auto chi = euler_characteristics(m);
  ASSERT_EQ(chi.size(), 1u);
  EXPECT_EQ(chi[0].characteristic, 2);
}

std::set<std::tuple<float, float, float>> vertex_positions(GMap& m) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  std::set<std::tuple<float, float, float>> out;
  foreach_cell(m, kVertex, [&](Dart d) { out.insert({pos[d].x, pos[d].y, pos[d].z}); });
  return out;
}

TEST(MeshImport, CubeFromObjOffPly) {
  TempDir dir;
  for (const auto& [name, text] :
       {std::pair{"cube.obj", cube_obj()}, std::pair{"cube.off", cube_off()},
        std::pair{"cube.ply", cube_ply_with_colors()}}) {
    SCOPED_TRACE(name);
    SurfaceBuildReport report;
    GMap m = import_surface_mesh(dir.write(name, text), {}, &report);
    expect_cube(m);
    EXPECT_EQ(report.boundary_edges, 0u);
    EXPECT_EQ(report.inconsistent_edges, 0u);  // the file's faces are all outward
    // the 8 corners of the unit cube, each once
    const auto positions = vertex_positions(m);
    EXPECT_EQ(positions.size(), 8u);
    for (const auto& [x, y, z] : positions) {
      EXPECT_TRUE(x == 0.0f || x == 1.0f);
      EXPECT_TRUE(y == 0.0f || y == 1.0f);
      EXPECT_TRUE(z == 0.0f || z == 1.0f);
    }
  }
}

// The colour of each face, found from where the face is (its centroid), not from its index.
TEST(MeshImport, PlyFaceColorsFollowTheirFaces) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("cube.ply", cube_ply_with_colors()));
  ASSERT_TRUE(m.has_attribute(kFace, kColorAttribute));
  auto color = m.attribute<glm::vec3>(kFace, kColorAttribute);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  int checked = 0;
  foreach_cell(m, kFace, [&](Dart f) {
    glm::vec3 sum(0.0f);
    int n = 0;
    foreach_dart_of_cell(m, kFace, f, [&](Dart d) {
      sum += pos[d];
      ++n;
    });
    const glm::vec3 c = sum / static_cast<float>(n);
    int k = -1;  // the cube face: the coordinate of the centroid that is 0 or 1
    for (int axis = 0; axis < 3; ++axis)
      if (c[axis] == 0.0f || c[axis] == 1.0f) k = 2 * axis + (c[axis] == 1.0f ? 1 : 0);
    ASSERT_GE(k, 0);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(color[f][ch], kCubeColors[k][ch] / 255.0f, 1e-6f);
    ++checked;
  });
  EXPECT_EQ(checked, 6);
}

TEST(MeshImport, TetrahedronFromStlJoinsEqualCorners) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("tet.stl", tetrahedron_stl()));
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(m.dart_count(), 24u);
  EXPECT_EQ(count_cells(m, kVertex), 4u);
  EXPECT_EQ(count_cells(m, kEdge), 6u);
  EXPECT_EQ(count_cells(m, kFace), 4u);
  EXPECT_EQ(free_darts(m, 2), 0u);
  EXPECT_EQ(euler_characteristics(m)[0].characteristic, 2);
}

TEST(MeshImport, QuadStripIsOpen) {
  TempDir dir;
  SurfaceBuildReport report;
  GMap m = import_surface_mesh(dir.write("strip.obj", quad_strip_obj()), {}, &report);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 8u);
  EXPECT_EQ(count_cells(m, kEdge), 10u);
  EXPECT_EQ(count_cells(m, kFace), 3u);
  EXPECT_EQ(report.boundary_edges, 8u);
  EXPECT_EQ(free_darts(m, 2), 16u);                          // two darts per boundary edge
  EXPECT_EQ(euler_characteristics(m)[0].characteristic, 1);  // a disc
}

TEST(MeshImport, EdgeWithThreeFacesIsRefused) {
  TempDir dir;
  const auto file = dir.write("fin.obj",
                              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                              "f 1 2 3\nf 2 1 4\nf 1 2 5\n");
  try {
    import_surface_mesh(file);
    FAIL() << "a non-manifold edge was accepted";
  } catch (const MeshImportError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr(file.string()));
    EXPECT_THAT(what,
                HasSubstr("non-manifold edge between vertex 0 (0, 0, 0) and vertex 1 (1, 0, 0)"));
    EXPECT_THAT(what, HasSubstr("shared by 3 faces (0, 1, 2)"));
    EXPECT_THAT(what, HasSubstr("at most two faces"));
  }
}

TEST(MeshImport, BowTieVertexIsRefusedOrSplit) {
  TempDir dir;
  const auto file =
      dir.write("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
  try {
    import_surface_mesh(file);
    FAIL() << "a non-manifold vertex was accepted";
  } catch (const MeshImportError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr(file.string()));
    EXPECT_THAT(what, HasSubstr("non-manifold vertex 0 (0, 0, 0)"));
    EXPECT_THAT(what, HasSubstr("2 separate fans"));
  }
  SurfaceBuildOptions split;
  split.split_nonmanifold_vertices = true;
  SurfaceBuildReport report;
  GMap m = import_surface_mesh(file, split, &report);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(report.split_vertices, 1u);
  EXPECT_EQ(count_cells(m, kVertex), 6u);  // two separate triangles
  EXPECT_EQ(count_cells(m, kFace + 1), 2u);
}

TEST(MeshImport, InconsistentOrientationIsAcceptedAndNoted) {
  TempDir dir;
  // both triangles run 2 -> 0 along their shared edge
  const auto file = dir.write("flip.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 4 3\n");
  SurfaceBuildReport report;
  GMap m = import_surface_mesh(file, {}, &report);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(report.inconsistent_edges, 1u);
  EXPECT_EQ(count_cells(m, kVertex), 4u);
  EXPECT_EQ(count_cells(m, kEdge), 5u);
}

TEST(MeshImport, SoupRulesNameTheFace) {
  PolygonSoup soup;
  soup.source = "soup";
  for (int i = 0; i < 4; ++i) soup.add_vertex(glm::vec3(static_cast<float>(i), 0.0f, 0.0f));
  soup.add_face({0, 1, 9});
  EXPECT_THROW(
      {
        try {
          make_surface_from_polygons(soup);
        } catch (const MeshImportError& e) {
          EXPECT_THAT(std::string(e.what()),
                      HasSubstr("face 0 refers to vertex 9 but the mesh has 4 vertices"));
          throw;
        }
      },
      MeshImportError);
  PolygonSoup twice = soup;
  twice.face_vertices = {0, 1, 0};
  try {
    make_surface_from_polygons(twice);
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("face 0 visits vertex 0 (0, 0, 0) twice"));
  }
}

TEST(MeshImport, UnreadableFilesNameTheFile) {
  TempDir dir;
  try {
    import_surface_mesh(dir.file("missing.obj"));
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("missing.obj"));
  }
  try {
    import_surface_mesh(dir.write("mesh.xyz", "1 2 3\n"));
    FAIL();
  } catch (const MeshImportError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("no reader for the extension '.xyz'"));
  }
}

TEST(MeshImport, FromAnOpenMeshMeshInMemory) {
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;  // default traits: other than SurfaceMesh on purpose
  std::vector<OpenMesh::VertexHandle> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(
        mesh.add_vertex(OpenMesh::Vec3f(static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1),
                                        static_cast<float>((i >> 2) & 1))));
  for (const auto& f : kCubeFaces) mesh.add_face(v[f[0]], v[f[1]], v[f[2]], v[f[3]]);
  expect_cube(make_surface_from_openmesh(mesh));
}

// --- export ----------------------------------------------------------------------------------

TEST(MeshExport, CubeHasOneMeshVertexPerVertexCell) {
  GMap m = make_box_surface({});
  MeshExtraction x;
  x.rebuild(m);
  const SurfaceMesh& mesh = x.mesh();
  EXPECT_EQ(mesh.n_vertices(), 8u);
  EXPECT_EQ(mesh.n_faces(), 6u);
  EXPECT_EQ(mesh.n_edges(),
            12u);  // OpenMesh joined every pair of faces: orientation was consistent
  EXPECT_EQ(x.duplicated_vertices(), 0u);
  for (const auto v : mesh.vertices()) EXPECT_FALSE(mesh.is_boundary(v));
  // the mappings: distinct vertex cells, one dart in each face
  std::set<std::uint32_t> cells(x.vertex_cells().begin(), x.vertex_cells().end());
  EXPECT_EQ(cells.size(), 8u);
  std::set<std::uint32_t> faces;
  for (const Dart d : x.face_darts()) {
    std::uint32_t smallest = d;
    foreach_dart_of_cell(m, kFace, d, [&](Dart e) { smallest = std::min(smallest, e); });
    faces.insert(smallest);
  }
  EXPECT_EQ(faces.size(), 6u);
  // mesh vertex i sits at the position of vertex cell vertex_cells()[i]
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
    const auto p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(i)));
    const glm::vec3 q = pos.at_slot(x.vertex_cells()[i]);
    EXPECT_EQ(glm::vec3(p[0], p[1], p[2]), q);
  }
}

TEST(MeshExport, FileRoundTripKeepsCellCounts) {
  TempDir dir;
  BoxOptions box;
  box.width = 2;
  box.height = 3;
  box.depth = 1;
  GMap quads = make_box_surface(box);
  for (const char* name : {"box.obj", "box.off", "box.ply"}) {
    SCOPED_TRACE(name);
    export_surface_mesh(quads, dir.file(name));
    GMap back = import_surface_mesh(dir.file(name));
    ASSERT_TRUE(back.is_valid());
    EXPECT_EQ(cell_counts(back), cell_counts(quads));
    EXPECT_EQ(vertex_positions(back), vertex_positions(quads));
  }
  // STL holds triangles only: a cone with one ring is all triangles
  ConeOptions cone;
  cone.segments = 7;
  GMap triangles = make_cone_surface(cone);
  export_surface_mesh(triangles, dir.file("cone.stl"));
  GMap back = import_surface_mesh(dir.file("cone.stl"));
  EXPECT_EQ(cell_counts(back), cell_counts(triangles));
}

TEST(MeshExport, UnsewnSeamBecomesSeparateVertices) {
  TempDir dir;
  GMap m = make_quad_grid(2, 1);
  MeshExtraction x;
  x.rebuild(m);
  EXPECT_EQ(x.mesh().n_vertices(), 6u);
  m.unsew(2, 2);  // darts 2, 3: the right edge of quad 0, shared with quad 1
  ASSERT_TRUE(m.is_valid());
  ASSERT_EQ(count_cells(m, kVertex), 8u);
  x.rebuild(m);
  EXPECT_EQ(x.mesh().n_vertices(), count_cells(m, kVertex));
  EXPECT_EQ(x.mesh().n_faces(), 2u);
  write_mesh_file(x, dir.file("torn.obj"));
  GMap back = import_surface_mesh(dir.file("torn.obj"));
  EXPECT_EQ(cell_counts(back), cell_counts(m));
  EXPECT_EQ(count_cells(back, kFace + 1), 2u);
}

TEST(MeshExport, HexahedraBoundaryOrAllFaces) {
  GMap m = make_hex_grid(2, 1, 1);
  MeshExtraction boundary;
  boundary.rebuild(m);
  EXPECT_EQ(boundary.mesh().n_faces(), 10u);
  EXPECT_EQ(boundary.mesh().n_vertices(), 12u);
  EXPECT_EQ(boundary.mesh().n_edges(), 20u);
  EXPECT_EQ(boundary.duplicated_vertices(), 0u);
  MeshExportOptions all;
  all.all_faces = true;
  MeshExtraction every(all);
  every.rebuild(m);
  EXPECT_EQ(every.mesh().n_faces(), 11u);  // the shared face once
  // the shared face meets three faces on each edge: OpenMesh takes it only with its own vertices
  EXPECT_EQ(every.mesh().n_vertices(), 12u + every.duplicated_vertices());
  EXPECT_GT(every.duplicated_vertices(), 0u);
  // the files keep the map's connectivity all the same: every face names the cells' vertices
  EXPECT_EQ(every.shared_vertex_count(), 12u);
  TempDir dir;
  ObjText text;
  write_obj_file(every, &m, dir.file("all.obj"), text);
  const PolygonSoup soup = read_polygon_soup(dir.file("all.obj"));
  EXPECT_EQ(soup.positions.size(), 12u);
  EXPECT_EQ(soup.face_count(), 11u);
  EXPECT_EQ(soup.face_vertices.size(), 44u);
  for (const std::uint32_t v : soup.face_vertices) EXPECT_LT(v, 12u);
}

TEST(MeshExport, RefreshPositionsFollowsTheMap) {
  GMap m = make_torus_surface({});
  MeshExtraction x;
  x.rebuild(m);
  const std::size_t faces = x.mesh().n_faces();
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (auto& p : pos.column().values()) p = 2.0f * p + glm::vec3(1.0f, 0.0f, 0.0f);
  x.refresh_positions(m);
  EXPECT_EQ(x.mesh().n_faces(), faces);
  for (std::size_t i = 0; i < x.mesh().n_vertices(); ++i) {
    const auto p = x.mesh().point(OpenMesh::VertexHandle(static_cast<int>(i)));
    EXPECT_EQ(glm::vec3(p[0], p[1], p[2]), pos.at_slot(x.vertex_cells()[i]));
  }
}

// OpenMesh's mesh is made on first use: one made before a refresh (and moved by it) and one made
// only after the refresh are the same, the copies of refused faces included, and both sit where
// the flat arrays the writers read say.
TEST(MeshExport, TheMeshMadeBeforeOrAfterARefreshIsTheSame) {
  GMap m = make_hex_grid(2, 1, 1);
  MeshExportOptions all;
  all.all_faces = true;  // the shared face meets three faces per edge: OpenMesh needs copies
  MeshExtraction early(all), late(all);
  early.rebuild(m);
  late.rebuild(m);
  ASSERT_GT(early.duplicated_vertices(), 0u);  // made now, before the move
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (auto& p : pos.column().values()) p = glm::vec3(3.0f * p.x, p.y - 1.0f, 0.5f * p.z);
  early.refresh_positions(m);
  late.refresh_positions(m);
  ASSERT_EQ(late.mesh().n_vertices(), early.mesh().n_vertices());
  EXPECT_EQ(late.duplicated_vertices(), early.duplicated_vertices());
  for (std::size_t i = 0; i < early.mesh().n_vertices(); ++i) {
    const OpenMesh::VertexHandle v(static_cast<int>(i));
    EXPECT_EQ(early.mesh().point(v), late.mesh().point(v)) << "vertex " << i;
    EXPECT_EQ(early.vertex_cells()[i], late.vertex_cells()[i]);
    const auto p = early.mesh().point(v);
    EXPECT_EQ(glm::vec3(p[0], p[1], p[2]), pos.at_slot(early.vertex_cells()[i])) << i;
  }
  for (std::size_t i = 0; i < early.shared_vertex_count(); ++i)
    EXPECT_EQ(early.shared_positions()[i], pos.at_slot(early.shared_vertex_cells()[i]));
}

TEST(MeshExport, FaceColorsSurviveAPlyRoundTrip) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("in.ply", cube_ply_with_colors()));
  export_surface_mesh(m, dir.file("out.ply"));
  GMap back = import_surface_mesh(dir.file("out.ply"));
  ASSERT_TRUE(back.has_attribute(kFace, kColorAttribute));
  // compare colour per face position (face centroid), file order may differ
  auto by_centroid = [](GMap& g) {
    auto pos = g.attribute<glm::vec3>(kVertex, kPositionAttribute);
    auto col = g.attribute<glm::vec3>(kFace, kColorAttribute);
    std::set<std::tuple<float, float, float, int, int, int>> out;
    foreach_cell(g, kFace, [&](Dart f) {
      glm::vec3 s(0.0f);
      foreach_dart_of_cell(g, kFace, f, [&](Dart d) { s += pos[d]; });
      s /= 8.0f;
      out.insert({s.x, s.y, s.z, static_cast<int>(col[f].r * 255.0f + 0.5f),
                  static_cast<int>(col[f].g * 255.0f + 0.5f),
                  static_cast<int>(col[f].b * 255.0f + 0.5f)});
    });
    return out;
  };
  EXPECT_EQ(by_centroid(back), by_centroid(m));
}

// --- voxelization -----------------------------------------------------------------------------

TEST(Voxelize, BoxMeshFileGivesItsVolumeInVoxels) {
  TempDir dir;
  BoxOptions box;
  box.width = 4;
  box.height = 2;
  box.depth = 3;
  box.size = glm::vec3(4.0f, 2.0f, 3.0f);  // unit quads: their diagonals pass through voxel centres
  export_surface_mesh(make_box_surface(box), dir.file("box.obj"));
  for (const InsideTest test : {InsideTest::ray_parity, InsideTest::winding_number}) {
    VoxelizeOptions o;
    o.voxel_size = 1.0f;
    o.test = test;
    GMap v = voxelize_mesh_file(dir.file("box.obj"), o);
    ASSERT_TRUE(v.is_valid());
    EXPECT_EQ(count_cells(v, kVolume), 4u * 2u * 3u);
    o.voxel_size = 0.0f;
    o.resolution = 8;  // voxels of 0.5
    EXPECT_EQ(count_cells(voxelize_mesh_file(dir.file("box.obj"), o), kVolume), 8u * 4u * 6u);
  }
}

TEST(Voxelize, OctahedronMatchesTheAnalyticInsideTest) {
  TempDir dir;
  // |x| + |y| + |z| <= 1
  const auto file =
      dir.write("octa.obj",
                "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n");
  const GMap surface = import_surface_mesh(file);
  // centres at odd multiples of 0.1: a sum of three of them is never exactly 1
  std::size_t expected = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const int s = std::abs(2 * i - 9) + std::abs(2 * j - 9) + std::abs(2 * k - 9);  // in tenths
        expected += s < 10 ? 1 : 0;
      }
  for (const InsideTest test : {InsideTest::ray_parity, InsideTest::winding_number}) {
    VoxelizeOptions o;
    o.resolution = 10;
    o.test = test;
    const VoxelGrid grid = voxelize_occupancy(surface, o);
    EXPECT_EQ(grid.width, 10u);
    EXPECT_NEAR(grid.origin.x, -1.0f, 1e-6f);
    EXPECT_EQ(grid.count(), expected);
  }
}

TEST(Voxelize, TorusRayParityAgreesWithWindingNumber) {
  TorusOptions t;
  t.major_segments = 16;
  t.minor_segments = 8;
  const GMap surface = make_torus_surface(t);
  VoxelizeOptions o;
  o.resolution = 20;
  const VoxelGrid ray = voxelize_occupancy(surface, o);
  o.test = InsideTest::winding_number;
  const VoxelGrid winding = voxelize_occupancy(surface, o);
  EXPECT_GT(ray.count(), 0u);
  EXPECT_EQ(ray.occupied, winding.occupied);
}

TEST(Voxelize, OpenMeshIsRefused) {
  TempDir dir;
  const auto file = dir.write("strip.obj", quad_strip_obj());
  try {
    voxelize_mesh_file(file);
    FAIL() << "an open surface was voxelized";
  } catch (const VoxelizeError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(file.string()));
    EXPECT_THAT(std::string(e.what()), HasSubstr("the surface is open"));
  }
}

}  // namespace
}  // namespace morphomap
