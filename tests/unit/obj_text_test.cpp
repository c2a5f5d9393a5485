// ObjText: OBJ text read back by OpenMesh's reader to the same mesh and positions, the same bytes
// on one thread and on two, and face colours as materials of a .mtl beside the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <tbb/global_control.h>
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/primitives.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::TempDir;

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A grid whose positions are not short decimals, so the shortest float text is exercised.
GMap wavy_grid(unsigned n) {
  GMap m = make_quad_grid(n, n);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  for (auto& p : pos.column().values())
    p = glm::vec3(p.x * 0.37f, p.y / 3.0f, std::sin(p.x * 0.7f) * std::cos(p.y * 1.3f) * 1e-3f);
  return m;
}

TEST(ObjText, OpenMeshReadsBackTheSameMeshAndEveryFloatExactly) {
  TempDir dir;
  GMap m = wavy_grid(12);
  m.unsew(2, 2);  // a seam: separate vertices on both sides
  MeshExtraction x;
  x.rebuild(m);
  ObjText text;
  write_obj_file(x, &m, dir.file("grid.obj"), text);
  // OpenMesh's own reader is the independent oracle (MorphoMap reads OBJ with its own)
  SurfaceMesh read;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(read, dir.file("grid.obj").string()));
  EXPECT_EQ(read.n_vertices(), x.mesh().n_vertices());
  EXPECT_EQ(read.n_faces(), x.mesh().n_faces());
  std::multiset<std::tuple<float, float, float>> written, back;
  for (const auto v : x.mesh().vertices())
    written.insert({x.mesh().point(v)[0], x.mesh().point(v)[1], x.mesh().point(v)[2]});
  for (const auto v : read.vertices())
    back.insert({read.point(v)[0], read.point(v)[1], read.point(v)[2]});
  EXPECT_EQ(back, written);  // bit for bit: the shortest text of a float reads back to that float
  GMap again = import_surface_mesh(dir.file("grid.obj"));
  ASSERT_TRUE(again.is_valid()) << again.validate().message;
  EXPECT_EQ(cell_counts(again), cell_counts(m));
  EXPECT_FALSE(std::filesystem::exists(dir.file("grid.mtl"))) << "no colours, no materials";
}

TEST(ObjText, TheBytesAreTheSameOnOneThreadAndOnTwo) {
  GMap m = wavy_grid(150);  // 22,801 vertices and 22,500 faces: several chunks of each
  MeshExtraction x;
  x.rebuild(m);
  std::string one, two;
  {
    tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    ObjText text;
    one = std::string(text.obj(x, &m, "unused.mtl"));
  }
  {
    tbb::global_control both(tbb::global_control::max_allowed_parallelism, 2);
    ObjText text;
    two = std::string(text.obj(x, &m, "unused.mtl"));
  }
  EXPECT_EQ(one, two);
  // one v line per mesh vertex and one f line per face, after the counts
  std::size_t v = 0, f = 0;
  std::istringstream lines(one);
  for (std::string line; std::getline(lines, line);) {
    v += line.rfind("v ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(v, x.mesh().n_vertices());
  EXPECT_EQ(f, x.mesh().n_faces());
}

TEST(ObjText, FaceColoursBecomeMaterialsOfAnMtlBesideTheFile) {
  TempDir dir;
  BoxOptions box;
  box.width = 2;
  box.height = 2;
  box.depth = 2;
  GMap m = make_box_surface(box);
  auto color = m.add_attribute<glm::vec3>(kFace, kColorAttribute);
  const glm::vec3 palette[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.2f, 0.3f, 0.9f}};
  std::size_t k = 0;
  foreach_cell(m, kFace, [&](Dart f) { color[f] = palette[k++ % 3]; });
  MeshExtraction x;
  x.rebuild(m);
  ASSERT_TRUE(x.has_colors());
  ObjText text;
  write_obj_file(x, &m, dir.file("box.obj"), text);
  const std::string obj = read_file(dir.file("box.obj"));
  const std::string mtl = read_file(dir.file("box.mtl"));
  EXPECT_THAT(obj, ::testing::HasSubstr("mtllib box.mtl\n"));

  // the materials' colours are the palette, each once
  std::map<std::string, glm::vec3> kd;
  std::istringstream materials(mtl);
  std::string name;
  for (std::string word; materials >> word;) {
    if (word == "newmtl") materials >> name;
    if (word == "Kd") materials >> kd[name].r >> kd[name].g >> kd[name].b;
  }
  std::set<std::tuple<float, float, float>> colours;
  for (const auto& [_, c] : kd) colours.insert({c.r, c.g, c.b});
  EXPECT_EQ(colours.size(), kd.size()) << "a colour named twice";
  EXPECT_EQ(colours, (std::set<std::tuple<float, float, float>>{
                         {1.0f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.2f, 0.3f, 0.9f}}));

  // every face is under a material, and the faces of each colour are a third of them
  std::map<std::string, std::size_t> faces_of;
  std::string current;
  std::istringstream lines(obj);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("usemtl ", 0) == 0) current = line.substr(7);
    if (line.rfind("f ", 0) == 0) {
      ASSERT_FALSE(current.empty()) << "a face before any usemtl";
      ++faces_of[current];
    }
  }
  EXPECT_EQ(faces_of.size(), 3u);
  for (const auto& [material, count] : faces_of)
    EXPECT_EQ(count, x.mesh().n_faces() / 3) << material;
}

}  // namespace
}  // namespace morphomap
