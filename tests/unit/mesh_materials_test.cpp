// Materials and axes through the mesh path: an OBJ's usemtl names onto the darts of its faces, kept
// by an unsew and by a checkpoint's copy, written back as usemtl with the source's library beside
// the frame; the Y-up export turns positions and normals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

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
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Three quads in a row: the first two "red", the third "blue"; a library that defines both, red
// with a texture beside it.
const char* kRedBlueStrip =
    "mtllib strip.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n"
    "v 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\n"
    "vn 0 0 1\n"
    "usemtl red\n"
    "f 1//1 2//1 6//1 5//1\n"
    "f 2//1 3//1 7//1 6//1\n"
    "usemtl blue\n"
    "f 3//1 4//1 8//1 7//1\n";
const char* kLibrary =
    "newmtl red\nKd 1 0 0\nmap_Kd textures/red.png\n"
    "newmtl blue\nKd 0 0 1\n";

/// Per face, left to right (by the x of its centre), the name of its material.
std::vector<std::string> materials_by_x(GMap& m) {
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  auto material = m.attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  std::vector<std::pair<float, std::string>> faces;
  foreach_cell(m, kFace, [&](Dart f) {
    float x = 0.0f;
    int n = 0;
    std::uint32_t value = material[f];
    foreach_dart_of_cell(m, kFace, f, [&](Dart d) {
      x += pos[d].x;
      ++n;
      EXPECT_EQ(material[d], value) << "a face's darts disagree on its material";
    });
    faces.emplace_back(x / static_cast<float>(n),
                       value == 0 ? "" : std::string(m.material_names()[value - 1]));
  });
  std::sort(faces.begin(), faces.end());
  std::vector<std::string> names;
  for (const auto& f : faces) names.push_back(f.second);
  return names;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Unsews the strip between its first and middle quads (the edge at x = 1).
void tear_red_seam(GMap& m) {
  const Dart seam = test::sewn_dart_at_x(m, 1.0f);
  ASSERT_NE(seam, kNoDart);
  m.unsew(2, seam);
}

TEST(MeshMaterials, UsemtlNamesLandOnTheFacesDartsAndSurviveATearAndACopy) {
  TempDir dir;
  dir.write("strip.mtl", kLibrary);
  GMap m = import_surface_mesh(dir.write("strip.obj", kRedBlueStrip));
  EXPECT_THAT(m.material_names(), ElementsAre("red", "blue"));
  EXPECT_EQ(m.material_library(), (dir.file("strip.mtl")).lexically_normal().string());
  EXPECT_THAT(materials_by_x(m), ElementsAre("red", "red", "blue"));
  tear_red_seam(m);
  ASSERT_TRUE(m.is_valid());
  EXPECT_THAT(materials_by_x(m), ElementsAre("red", "red", "blue"));
  GMap copy = m;
  EXPECT_THAT(materials_by_x(copy), ElementsAre("red", "red", "blue"));
  EXPECT_EQ(copy.material_library(), m.material_library());
}

TEST(MeshMaterials, TheFrameSaysUsemtlAndCarriesTheSourcesLibraryAndNewNames) {
  TempDir dir;
  dir.write("strip.mtl", kLibrary);
  GMap m = import_surface_mesh(dir.write("strip.obj", kRedBlueStrip));
  tear_red_seam(m);
  // a tear's own material on the last face, as core.Unsew's exposed_material gives it
  const std::uint32_t torn = m.material_value("torn");
  auto material = m.attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_cell(m, kFace, [&](Dart f) {
    if (pos[f].x >= 2.0f && pos[m.alpha(0, f)].x >= 2.0f)
      foreach_dart_of_cell(m, kFace, f, [&](Dart d) { material[d] = torn; });
  });

  std::filesystem::create_directories(dir.file("out"));
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("out/frame_0001.obj"), text);
  GMap back = import_surface_mesh(dir.file("out/frame_0001.obj"));
  EXPECT_THAT(materials_by_x(back), ElementsAre("red", "red", "torn"));
  const std::string mtl = file_text(dir.file("out/frame_0001.mtl"));
  EXPECT_THAT(mtl, HasSubstr("newmtl red\nKd 1 0 0\n"));
  // the copy lives elsewhere: its texture path is the source's, made absolute
  EXPECT_THAT(mtl, HasSubstr("map_Kd " + (dir.file("textures/red.png")).string() + "\n"));
  EXPECT_THAT(mtl, HasSubstr("newmtl blue\n"));
  EXPECT_THAT(mtl, HasSubstr("newmtl torn\nKd "));  // not in the library: an entry of its own
}

TEST(MeshMaterials, ALibraryThatIsGoneStillGivesEveryNameAnEntry) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kRedBlueStrip));  // no strip.mtl beside it
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("frame.obj"), text);
  const std::string mtl = file_text(dir.file("frame.mtl"));
  EXPECT_THAT(mtl, HasSubstr("newmtl red\nKd "));
  EXPECT_THAT(mtl, HasSubstr("newmtl blue\nKd "));
  EXPECT_THAT(file_text(dir.file("frame.obj")), HasSubstr("mtllib frame.mtl\nv "));
}

// A map with face colours (clusters) and a crack material on some faces: the named faces say their
// name, the others keep their colour's material.
TEST(MeshMaterials, NamedFacesAndColouredFacesShareTheFile) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kRedBlueStrip));
  auto color = m.add_attribute<glm::vec3>(kFace, kColorAttribute);
  auto material = m.attribute<std::uint32_t>(kDartLevel, kMaterialAttribute);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  foreach_dart(m, [&](Dart d) { material[d] = 0; });  // forget the file's names
  const std::uint32_t crack = m.material_value("crack");
  foreach_cell(m, kFace, [&](Dart f) {
    glm::vec3 centre(0.0f);
    foreach_dart_of_cell(m, kFace, f, [&](Dart d) { centre += pos[d] / 8.0f; });
    color[f] = centre.x < 1.0f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    if (centre.x > 2.0f) foreach_dart_of_cell(m, kFace, f, [&](Dart d) { material[d] = crack; });
  });
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("mixed.obj"), text);
  GMap back = import_surface_mesh(dir.file("mixed.obj"));
  const auto names = materials_by_x(back);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[2], "crack");
  EXPECT_THAT(names[0], ::testing::StartsWith("color_"));
  EXPECT_THAT(names[1], ::testing::StartsWith("color_"));
  EXPECT_NE(names[0], names[1]) << "two colours, two materials";
  const std::string mtl = file_text(dir.file("mixed.mtl"));
  EXPECT_THAT(mtl, HasSubstr("newmtl " + names[0] + "\nKd 1 0 0\n"));
  EXPECT_THAT(mtl, HasSubstr("newmtl crack\n"));
}

TEST(MeshMaterials, YUpTurnsPositionsAndNormalsAndKeepsTheFacesOrientation) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kRedBlueStrip));
  MeshExportOptions options;
  options.up_axis = UpAxis::y;
  MeshExtraction x(options);
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("y_up.obj"), text);
  const PolygonSoup soup = read_polygon_soup(dir.file("y_up.obj"));
  const PolygonSoup source = read_polygon_soup(dir.file("strip.obj"));
  // every source vertex (x, y, z) is in the file as (x, z, -y)
  for (const glm::vec3& p : source.positions)
    EXPECT_NE(std::find(soup.positions.begin(), soup.positions.end(), glm::vec3(p.x, p.z, -p.y)),
              soup.positions.end())
        << p.x << " " << p.y;
  ASSERT_FALSE(soup.corner_normals.empty());
  for (const glm::vec3& n : soup.corner_normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
  // the faces' winding turns with them: each face's geometric normal is still its vn
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto c = soup.face(f);
    const glm::vec3 a = soup.positions[c[0]], b = soup.positions[c[1]], d = soup.positions[c[2]];
    const glm::vec3 normal = glm::cross(b - a, d - a);
    EXPECT_GT(glm::dot(normal, glm::vec3(0, 1, 0)), 0.0f) << "face " << f;
  }
}

}  // namespace
}  // namespace morphomap
