// The OBJ reader: per-corner texture coordinates and normals onto the darts, kept through an unsew
// and written back; the file's vertex order kept as "source_vertex"; malformed lines refused with
// their line number.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

// Three quads in a row, 1 x 1 each, with a UV map that gives each quad its own island (so the
// vertices between quads have two UVs, as at a UV seam) and one normal.
const char* kStrip =
    "# three quads\n"
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n"
    "v 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\n"
    "vt 0 0\nvt 0.25 0\nvt 0.25 1\nvt 0 1\n"
    "vt 0.375 0\nvt 0.625 0\nvt 0.625 1\nvt 0.375 1\n"
    "vt 0.75 0\nvt 1 0\nvt 1 1\nvt 0.75 1\n"
    "vn 0 0 1\n"
    "f 1/1/1 2/2/1 6/3/1 5/4/1\n"
    "f 2/5/1 3/6/1 7/7/1 6/8/1\n"
    "f 3/9/1 4/10/1 8/11/1 7/12/1\n";

using Corner = std::tuple<float, float, float, float, float>;  // position, uv

/// Per face (by its centroid), the set of its corners' positions and texture coordinates.
std::map<std::pair<float, float>, std::set<Corner>> corners_by_face(GMap& m) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto uv = m.attribute<glm::vec2>(kDartLevel, kUvAttribute);
  std::map<std::pair<float, float>, std::set<Corner>> out;
  foreach_cell(m, kFace, [&](Dart f) {
    glm::vec3 centre(0.0f);
    std::set<Corner> corners;
    std::size_t n = 0;
    foreach_dart_of_cell(m, kFace, f, [&](Dart d) {
      centre += pos[d];
      ++n;
      corners.insert(Corner{pos[d].x, pos[d].y, pos[d].z, uv[d].x, uv[d].y});
    });
    centre /= static_cast<float>(n);
    out[{centre.x, centre.y}] = corners;
  });
  return out;
}

TEST(ObjReader, CornerTextureCoordinatesAndNormalsLandOnTheDarts) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kStrip));
  ASSERT_TRUE(m.is_valid()) << m.validate().message;
  ASSERT_TRUE(m.has_attribute(kDartLevel, kUvAttribute));
  ASSERT_TRUE(m.has_attribute(kDartLevel, kNormalAttribute));
  // the middle quad's corners carry its own island's coordinates
  const auto faces = corners_by_face(m);
  ASSERT_EQ(faces.size(), 3u);
  EXPECT_EQ(
      faces.at({1.5f, 0.5f}),
      (std::set<Corner>{
          {1, 0, 0, 0.375f, 0}, {2, 0, 0, 0.625f, 0}, {2, 1, 0, 0.625f, 1}, {1, 1, 0, 0.375f, 1}}));
  auto normal = m.attribute<glm::vec3>(kDartLevel, kNormalAttribute);
  foreach_dart(m, [&](Dart d) { EXPECT_EQ(normal[d], glm::vec3(0, 0, 1)); });
  // every vertex cell knows its line in the file
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto source = m.attribute<std::uint32_t>(kVertex, kSourceVertexAttribute);
  foreach_cell(m, kVertex, [&](Dart v) {
    const std::uint32_t i = source[v];
    EXPECT_EQ(pos[v], glm::vec3(static_cast<float>(i % 4), static_cast<float>(i / 4), 0.0f)) << i;
  });
}

TEST(ObjReader, BothLipsOfATearKeepTheirUvsThroughTheExportedFile) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kStrip));
  const auto before = corners_by_face(m);
  // tear the strip between the first and the middle quad (the edge at x = 1)
  const Dart seam = test::sewn_dart_at_x(m, 1.0f);
  ASSERT_NE(seam, kNoDart);
  m.unsew(2, seam);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(count_cells(m, kVertex), 10u);  // the two seam vertices split
  EXPECT_EQ(corners_by_face(m), before) << "an unsew changed a corner's coordinates";

  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("torn.obj"), text);
  GMap back = import_surface_mesh(dir.file("torn.obj"));
  ASSERT_TRUE(back.is_valid());
  EXPECT_EQ(count_cells(back, kVertex), 10u);
  EXPECT_EQ(count_cells(back, kFace + 1), 2u);  // two pieces
  EXPECT_EQ(corners_by_face(back), before) << "the file's vt lines lost a lip's coordinates";
}

TEST(ObjReader, MalformedLinesAreRefusedWithTheirLineNumber) {
  TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf /2 2 3\n", ":4: face corner '/2': expected a vertex index"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: face corner '4': vertex 4 does not exist (3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "vertex -4 does not exist"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n", "texture 2 does not exist (1 read"},
      {"v 0 0 0\nv 1 ! 0\n", ":2: expected y as a finite number, found '!'"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: a face needs at least 3 corners, this one has 2"},
      {"v 0 0 0\n", "the file has no face"},
  };
  for (const auto& [text, message] : cases)
    test::expect_import_refused(dir, "bad.obj", text, message);
  // negative indices count back from the last vertex read
  GMap m =
      import_surface_mesh(dir.write("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"));
  EXPECT_EQ(count_cells(m, kFace), 1u);
}

}  // namespace
}  // namespace morphomap
