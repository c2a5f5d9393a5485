// Per-vertex colours (issue 18): read from OBJ (`v x y z r g b`), OFF (COFF) and PLY (vertex red,
// green, blue, alpha) as the files hold them and as OpenMesh's readers read them (the oracle);
// kept on the vertex cells, so both pieces of a vertex that a tear splits keep the colour; written
// back by the OBJ, PLY and VTK exporters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/ply_writer.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/vtk_series.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

constexpr int kVertices = 8;  // three quads in a row: x = 0..3, y = 0..1

glm::vec3 strip_position(int i) {
  return {static_cast<float>(i % 4), static_cast<float>(i / 4), 0.0f};
}
/// Vertex i's colour, in bytes: every channel different from vertex to vertex, alpha too.
std::array<int, 4> strip_color_bytes(int i) {
  return {30 * i + 5, 250 - 31 * i, (97 * i) % 256, 255 - 20 * i};
}
glm::vec4 strip_color(int i, bool alpha = true) {
  const auto b = strip_color_bytes(i);
  return {static_cast<float>(b[0]) / 255.0f, static_cast<float>(b[1]) / 255.0f,
          static_cast<float>(b[2]) / 255.0f, alpha ? static_cast<float>(b[3]) / 255.0f : 1.0f};
}
const int kStripFaces[3][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}};

std::string number_text(float v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string position_text(int i) {
  const glm::vec3 p = strip_position(i);
  return number_text(p.x) + " " + number_text(p.y) + " " + number_text(p.z);
}

std::string obj_strip() {
  std::string out;
  for (int i = 0; i < kVertices; ++i) {
    const glm::vec4 c = strip_color(i);
    out += "v " + position_text(i) + " " + number_text(c.r) + " " + number_text(c.g) + " " +
           number_text(c.b) + "\n";
  }
  for (const auto& f : kStripFaces)
    out += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
           std::to_string(f[2] + 1) + " " + std::to_string(f[3] + 1) + "\n";
  return out;
}

std::string off_faces() {
  std::string out;
  for (const auto& f : kStripFaces)
    out += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
           " " + std::to_string(f[3]) + "\n";
  return out;
}

/// COFF, the colour as 4 bytes after x y z (what OpenMesh and MeshLab write).
std::string coff_strip() {
  std::string out = "COFF\n8 3 0\n";
  for (int i = 0; i < kVertices; ++i) {
    const auto b = strip_color_bytes(i);
    out += position_text(i) + " " + std::to_string(b[0]) + " " + std::to_string(b[1]) + " " +
           std::to_string(b[2]) + " " + std::to_string(b[3]) + "\n";
  }
  return out + off_faces();
}

std::string ply_header(const std::string& format, const std::string& color_type, bool alpha) {
  std::string out =
      "ply\nformat " + format +
      " 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n";
  for (const char* c : {"red", "green", "blue"}) out += "property " + color_type + " " + c + "\n";
  if (alpha) out += "property " + color_type + " alpha\n";
  return out + "element face 3\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string ascii_ply_strip() {
  std::string out = ply_header("ascii", "uchar", true);
  for (int i = 0; i < kVertices; ++i) {
    const auto b = strip_color_bytes(i);
    out += position_text(i) + " " + std::to_string(b[0]) + " " + std::to_string(b[1]) + " " +
           std::to_string(b[2]) + " " + std::to_string(b[3]) + "\n";
  }
  return out + off_faces();
}

template <class T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

/// Binary, the colour as floats from 0 to 1 without alpha.
std::string binary_ply_strip() {
  std::string out = ply_header("binary_little_endian", "float", false);
  for (int i = 0; i < kVertices; ++i) {
    const glm::vec3 p = strip_position(i);
    const glm::vec4 c = strip_color(i);
    for (const float v : {p.x, p.y, p.z, c.r, c.g, c.b}) put(out, v);
  }
  for (const auto& f : kStripFaces) {
    put(out, std::uint8_t{4});
    for (const int v : f) put(out, static_cast<std::int32_t>(v));
  }
  return out;
}

void expect_colors(const std::vector<glm::vec4>& colors, bool alpha, const std::string& what) {
  ASSERT_EQ(colors.size(), static_cast<std::size_t>(kVertices)) << what;
  for (int i = 0; i < kVertices; ++i)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(colors[static_cast<std::size_t>(i)][k], strip_color(i, alpha)[k], 1e-6f)
          << what << ": vertex " << i << " channel " << k;
}

TEST(VertexColors, ReadAsWrittenAndAsOpenMeshReadsThem) {
  TempDir dir;
  struct Case {
    const char* name;
    std::string bytes;
    bool alpha;
  };
  const Case cases[] = {{"strip.obj", obj_strip(), false},
                        {"strip.off", coff_strip(), true},
                        {"ascii.ply", ascii_ply_strip(), true},
                        {"binary.ply", binary_ply_strip(), false}};
  for (const auto& c : cases) {
    const auto file = dir.write(c.name, c.bytes);
    const PolygonSoup ours = read_polygon_soup(file);
    expect_colors(ours.vertex_colors, c.alpha, c.name);
    const PolygonSoup oracle = read_polygon_soup_with_openmesh(file);
    ASSERT_EQ(oracle.vertex_colors.size(), ours.vertex_colors.size()) << c.name;
    for (std::size_t v = 0; v < ours.vertex_colors.size(); ++v)
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(ours.vertex_colors[v][k], oracle.vertex_colors[v][k], 1e-6f)
            << c.name << ": vertex " << v << " channel " << k << " differs from OpenMesh's";
  }
}

TEST(VertexColors, OffAfterANormalAndWithoutAColour) {
  TempDir dir;
  // CNOFF: the normal comes first; a C vertex line without a colour has none (white)
  std::string text = "CNOFF\n8 3 0\n";
  for (int i = 0; i < kVertices; ++i) {
    const glm::vec4 c = strip_color(i);
    text += position_text(i) + " 0 0 1" +
            (i == 3 ? std::string()
                    : " " + number_text(c.r) + " " + number_text(c.g) + " " + number_text(c.b)) +
            "\n";
  }
  const PolygonSoup soup = read_polygon_soup(dir.write("normals.off", text + off_faces()));
  ASSERT_EQ(soup.vertex_colors.size(), 8u);
  EXPECT_EQ(soup.vertex_colors[3], glm::vec4(1.0f));
  EXPECT_NEAR(soup.vertex_colors[5].g, strip_color(5).g, 1e-6f);
  EXPECT_EQ(soup.vertex_colors[5].a, 1.0f);
  // a face-coloured COFF (colours on the face lines only) has no vertex colours
  std::string faces_only = "COFF\n8 3 0\n";
  for (int i = 0; i < kVertices; ++i) faces_only += position_text(i) + "\n";
  EXPECT_TRUE(
      read_polygon_soup(dir.write("faces.off", faces_only + off_faces())).vertex_colors.empty());
}

/// Per vertex cell, whether its colour is its source vertex's; and the cell count.
std::size_t expect_cells_keep_their_colour(GMap& m, const std::string& what) {
  auto color = m.attribute<glm::vec4>(kVertex, kVertexColorAttribute);
  auto source = m.attribute<std::uint32_t>(kVertex, kSourceVertexAttribute);
  std::size_t cells = 0;
  foreach_cell(m, kVertex, [&](Dart v) {
    ++cells;
    const auto i = static_cast<int>(source[v]);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(color[v][k], strip_color(i)[k], 1e-6f) << what << ": source vertex " << i;
  });
  return cells;
}

TEST(VertexColors, BothPiecesOfASplitVertexKeepTheColour) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.ply", ascii_ply_strip()));
  ASSERT_TRUE(m.has_attribute(kVertex, kVertexColorAttribute));
  EXPECT_EQ(expect_cells_keep_their_colour(m, "at rest"), 8u);
  const Dart seam = test::sewn_dart_at_x(m, 1.0f);
  ASSERT_NE(seam, kNoDart);
  m.unsew(2, seam);
  ASSERT_TRUE(m.is_valid());
  EXPECT_EQ(expect_cells_keep_their_colour(m, "torn"), 10u);  // vertices 1 and 5 split
}

TEST(VertexColors, TheObjPlyAndVtkExportersWriteThem) {
  TempDir dir;
  GMap m = import_surface_mesh(dir.write("strip.ply", ascii_ply_strip()));
  m.unsew(2, test::sewn_dart_at_x(m, 2.0f));
  MeshExtraction x;
  x.rebuild(m);
  // a written vertex's colour is the one of the strip's vertex at its position (the torn
  // vertices' two pieces both have it)
  auto expected = [](const glm::vec3& p, bool alpha) {
    for (int i = 0; i < kVertices; ++i)
      if (strip_position(i) == p) return strip_color(i, alpha);
    ADD_FAILURE() << "a vertex at (" << p.x << ", " << p.y << ", " << p.z << ")";
    return glm::vec4(0.0f);
  };

  ObjText text;
  write_obj_file(x, &m, dir.file("torn.obj"), text);
  PlyWriter ply;
  write_ply_file(x, &m, dir.file("torn.ply"), ply);
  struct Written {
    const char* name;
    bool alpha;  // OBJ's vertex colours have none
  };
  for (const Written w : {Written{"torn.obj", false}, Written{"torn.ply", true}}) {
    // OpenMesh's reader is the oracle for what the file holds
    const PolygonSoup back = read_polygon_soup_with_openmesh(dir.file(w.name));
    ASSERT_EQ(back.positions.size(), 10u) << w.name;
    ASSERT_EQ(back.vertex_colors.size(), 10u) << w.name;
    for (std::size_t v = 0; v < 10; ++v)
      for (int k = 0; k < (w.alpha ? 4 : 3); ++k)
        EXPECT_NEAR(back.vertex_colors[v][k], expected(back.positions[v], w.alpha)[k], 1e-6f)
            << w.name << ": vertex " << v << " channel " << k;
  }

  VtkSeriesWriter vtk;
  vtk.configure("frame", VtkEncoding::ascii);
  vtk.write_frame(dir.file(""), x, m, true, nullptr, 0, 0.0);
  std::ifstream vtu(dir.file("frame_0000.vtu"));
  std::ostringstream vtu_text;
  vtu_text << vtu.rdbuf();
  EXPECT_THAT(vtu_text.str(), HasSubstr("Name=\"vertex_color\" NumberOfComponents=\"4\""));
}

TEST(VertexColors, ObjRefusesWhatIsNotAColour) {
  TempDir dir;
  const std::string face = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"v 0 0 0 0.5 0.5\n", ":1: 2 numbers after x y z: expected 1 (w) or a colour of 3"},
      {"v 0 0 0 0.5 1.5 0\n", ":1: a vertex colour's components lie in 0 to 1, found '1.5'"},
      {"v 0 0 0 0.1 0.2 0.3 0.4 0.5\n", ":1: expected at most 4 numbers after x y z"},
      {"v 0 0 0 0.1 red 0.3\n", ":1: expected a number after x y z (a w, or a colour r g b"},
  };
  for (const auto& c : cases) {
    const auto file = dir.write("bad.obj", std::string(c.text) + face);
    try {
      (void)read_polygon_soup(file);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const MeshImportError& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.text;
    }
  }
  // a w alone is read and not kept, as before
  EXPECT_TRUE(read_polygon_soup(dir.write("w.obj", "v 0 0 0 1\n" + face)).vertex_colors.empty());
}

}  // namespace
}  // namespace morphomap
