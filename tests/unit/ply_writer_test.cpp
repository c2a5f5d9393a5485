// The PLY writer: a strip with a UV seam and a tear written as binary PLY; OpenMesh's reader (an
// independent one) reads its positions and faces, and every face corner's s, t and normal in the
// file are the corner's values on the map's darts.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/ply_writer.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/grid_builders.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::TempDir;

// Two quads with islands of their own in UV space (the vertices between them have two UVs).
const char* kSeamStrip =
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
    "vt 0 0\nvt 0.4 0\nvt 0.4 1\nvt 0 1\nvt 0.6 0\nvt 1 0\nvt 1 1\nvt 0.6 1\n"
    "vn 0 0 1\n"
    "f 1/1/1 2/2/1 5/3/1 4/4/1\n"
    "f 2/5/1 3/6/1 6/7/1 5/8/1\n";

struct PlyVertex {
  float x, y, z, nx, ny, nz, s, t;
};

/// The vertices and faces of a binary PLY with x y z nx ny nz s t and uchar-int face lists.
void read_ply(const std::filesystem::path& file, std::vector<PlyVertex>& vertices,
              std::vector<std::vector<std::int32_t>>& faces) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> properties;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    words >> a >> b;
    if (a == "element" && b == "vertex") words >> nv;
    if (a == "element" && b == "face") words >> nf;
    if (a == "property" && b == "float") properties.push_back(line.substr(15));
  }
  ASSERT_EQ(properties, (std::vector<std::string>{"x", "y", "z", "nx", "ny", "nz", "s", "t"}));
  vertices.resize(nv);
  in.read(reinterpret_cast<char*>(vertices.data()), static_cast<std::streamsize>(nv * 32));
  for (std::size_t f = 0; f < nf; ++f) {
    std::uint8_t n = 0;
    in.read(reinterpret_cast<char*>(&n), 1);
    std::vector<std::int32_t> face(n);
    in.read(reinterpret_cast<char*>(face.data()), n * 4);
    faces.push_back(face);
  }
  ASSERT_TRUE(in) << "the file is shorter than its header says";
  EXPECT_EQ(in.peek(), std::char_traits<char>::eof()) << "bytes after the last face";
}

/// `m` written as PLY to `file` and read back.
void write_and_read(const GMap& m, const std::filesystem::path& file,
                    std::vector<PlyVertex>& vertices,
                    std::vector<std::vector<std::int32_t>>& faces) {
  MeshExtraction x;
  x.rebuild(m);
  PlyWriter writer;
  write_ply_file(x, &m, file, writer);
  read_ply(file, vertices, faces);
}

using CornerValues = std::tuple<float, float, float, float, float>;  // position, uv

TEST(PlyWriter, EveryCornerKeepsItsUvAndNormalAndOpenMeshReadsTheFile) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kSeamStrip));
  // a tear between the quads: the seam's vertices split, each lip keeps its UVs
  const Dart seam = test::sewn_dart_at_x(m, 1.0f);
  ASSERT_NE(seam, kNoDart);
  auto pos = m.attribute<glm::vec3>(kVertex, kPositionAttribute);
  m.unsew(2, seam);
  std::set<CornerValues> expected;
  auto uv = m.attribute<glm::vec2>(kDartLevel, kUvAttribute);
  foreach_dart(m, [&](Dart d) {
    expected.insert({pos[d].x, pos[d].y, pos[d].z, uv[d].x, uv[d].y});
  });

  std::vector<PlyVertex> vertices;
  std::vector<std::vector<std::int32_t>> faces;
  write_and_read(m, dir.file("strip.ply"), vertices, faces);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(vertices.size(),
            8u);  // each quad's four corners: the seam is split by the tear and the UVs
  std::set<CornerValues> written;
  for (const auto& face : faces)
    for (const std::int32_t v : face) {
      ASSERT_LT(static_cast<std::size_t>(v), vertices.size());
      const PlyVertex& p = vertices[static_cast<std::size_t>(v)];
      written.insert({p.x, p.y, p.z, p.s, p.t});
      EXPECT_EQ(glm::vec3(p.nx, p.ny, p.nz), glm::vec3(0, 0, 1));
    }
  EXPECT_EQ(written, expected);

  const PolygonSoup oracle = read_polygon_soup_with_openmesh(dir.file("strip.ply"));
  EXPECT_EQ(oracle.positions.size(), vertices.size());
  EXPECT_EQ(oracle.face_count(), 2u);
  const PolygonSoup ours = read_polygon_soup(dir.file("strip.ply"));
  EXPECT_EQ(ours.face_vertices, oracle.face_vertices);
}

TEST(PlyWriter, CornersThatAgreeShareAVertex) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.obj", kSeamStrip));
  auto uv = m.attribute<glm::vec2>(kDartLevel, kUvAttribute);
  foreach_dart(m, [&](Dart d) { uv[d] = glm::vec2(0.5f); });  // one UV everywhere: no seam
  std::vector<PlyVertex> vertices;
  std::vector<std::vector<std::int32_t>> faces;
  write_and_read(m, dir.file("joined.ply"), vertices, faces);
  EXPECT_EQ(vertices.size(), 6u) << "the mesh's own vertices, none split";
}

}  // namespace
}  // namespace morphomap
