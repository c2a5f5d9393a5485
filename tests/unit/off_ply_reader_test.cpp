// MorphoMap's OFF and PLY readers: on files OpenMesh reads right, the same soup as OpenMesh's
// readers (the independent oracle: positions, faces in file order, face colours); on what
// OpenMesh reads wrong or not at all (comments, face colours without C, lists on vertices, faces
// before vertices, 4OFF), the values written into the file; every refusal with its message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "geometry_test_support.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/mesh_import.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/primitives.hpp"

namespace morphomap {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

// --- the meshes written into the files ---------------------------------------------------------

/// Twelve vertices whose coordinates are not short decimals, and faces of 3, 4 and 5 vertices in
/// no particular order, each with its own colour.
struct SoupSample {
  std::vector<glm::vec3> positions;
  std::vector<std::vector<int>> faces;
  std::vector<std::array<int, 4>> colors;  // RGBA, 0-255
};

SoupSample mixed_polygons() {
  SoupSample s;
  for (int i = 0; i < 12; ++i)
    s.positions.emplace_back(0.37f * static_cast<float>(i % 4) - 1.5f,
                             static_cast<float>(i / 4) / 3.0f,
                             std::sin(0.7f * static_cast<float>(i)) * 1e-3f);
  s.faces = {{0, 1, 5, 4}, {1, 2, 6},     {1, 6, 5},  {2, 3, 7, 11, 6},
             {4, 5, 9, 8}, {5, 6, 10, 9}, {6, 11, 10}};
  for (int f = 0; f < 7; ++f)
    s.colors.push_back({(37 * f) % 256, (91 * f + 13) % 256, 255, 17 * f});
  return s;
}

std::string shortest_text(float v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string off_vertex_lines(const SoupSample& s, const std::string& extra) {
  std::string out;
  for (const auto& p : s.positions)
    out += shortest_text(p.x) + " " + shortest_text(p.y) + " " + shortest_text(p.z) + extra + "\n";
  return out;
}

std::string face_indices_text(const std::vector<int>& face) {
  std::string out = std::to_string(face.size());
  for (const int v : face) out += " " + std::to_string(v);
  return out;
}

enum class ColorText { none, rgb_ints, rgba_ints, rgba_floats };

std::string color_text(const std::array<int, 4>& c, ColorText how) {
  switch (how) {
    case ColorText::none:
      return "";
    case ColorText::rgb_ints:
      return " " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
    case ColorText::rgba_ints:
      return color_text(c, ColorText::rgb_ints) + " " + std::to_string(c[3]);
    case ColorText::rgba_floats: {
      std::string out;
      for (const int k : c) {
        // with a decimal point: OpenMesh tells floats from integers by the first number's '.'
        const std::string number = shortest_text(static_cast<float>(k) / 255.0f);
        out += " " + number + (number.find('.') == std::string::npos ? ".0" : "");
      }
      return out;
    }
  }
  return "";
}

std::string off_text(const SoupSample& s, const std::string& keyword, const std::string& extra,
                     ColorText colors) {
  std::string out = keyword + "\n" + std::to_string(s.positions.size()) + " " +
                    std::to_string(s.faces.size()) + " 0\n" + off_vertex_lines(s, extra);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    out += face_indices_text(s.faces[f]) + color_text(s.colors[f], colors) + "\n";
  return out;
}

template <class T>
void append_binary(std::string& out, T value, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

struct PlyLayout {
  std::string format = "ascii";  // or binary_little_endian, binary_big_endian
  bool doubles = false;          // x y z as double (else float)
  bool normals = false;          // a float nx ny nz after x y z
  std::string count_type = "uchar", index_type = "int", list_name = "vertex_indices";
  bool colors = false, alpha = false;
  bool extra_element = false;  // an element after the faces with a list of floats
};

std::string ply_text(const SoupSample& s, const PlyLayout& l) {
  const bool binary = l.format != "ascii", big = l.format == "binary_big_endian";
  const char* coordinate = l.doubles ? "double" : "float";
  std::string out = "ply\nformat " + l.format + " 1.0\ncomment made by the test\nelement vertex " +
                    std::to_string(s.positions.size()) + "\n";
  for (const char* c : {"x", "y", "z"})
    out += "property " + std::string(coordinate) + " " + c + "\n";
  if (l.normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(s.faces.size()) + "\nproperty list " + l.count_type +
         " " + l.index_type + " " + l.list_name + "\n";
  if (l.colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (l.alpha) out += "property uchar alpha\n";
  if (l.extra_element) out += "element material 2\nproperty list int float weights\n";
  out += "end_header\n";
  for (const auto& p : s.positions) {
    for (int k = 0; k < 3; ++k) {
      if (!binary)
        out += (k ? " " : "") + shortest_text(p[k]);
      else if (l.doubles)
        append_binary<double>(out, p[k], big);
      else
        append_binary<float>(out, p[k], big);
    }
    if (l.normals) {
      if (binary)
        for (const float n : {0.0f, 0.0f, 1.0f}) append_binary<float>(out, n, big);
      else
        out += " 0 0 1";
    }
    if (!binary) out += "\n";
  }
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const auto& c = s.colors[f];
    if (!binary) {
      out += face_indices_text(s.faces[f]) +
             color_text(c, !l.colors ? ColorText::none
                           : l.alpha ? ColorText::rgba_ints
                                     : ColorText::rgb_ints) +
             "\n";
      continue;
    }
    const auto n = s.faces[f].size();
    if (l.count_type == "uchar")
      append_binary<std::uint8_t>(out, static_cast<std::uint8_t>(n), big);
    else
      append_binary<std::int32_t>(out, static_cast<std::int32_t>(n), big);
    for (const int v : s.faces[f]) {
      if (l.index_type == "int")
        append_binary<std::int32_t>(out, v, big);
      else
        append_binary<std::uint32_t>(out, static_cast<std::uint32_t>(v), big);
    }
    for (int k = 0; k < (l.colors ? (l.alpha ? 4 : 3) : 0); ++k)
      append_binary<std::uint8_t>(out, static_cast<std::uint8_t>(c[k]), big);
  }
  if (l.extra_element)
    for (int m = 0; m < 2; ++m) {
      if (!binary) {
        out += "2 0.25 0.75\n";
        continue;
      }
      append_binary<std::int32_t>(out, 2, big);
      append_binary<float>(out, 0.25f, big);
      append_binary<float>(out, 0.75f, big);
    }
  return out;
}

// --- comparing soups ---------------------------------------------------------------------------

void expect_same_soup(const PolygonSoup& ours, const PolygonSoup& oracle, float color_tolerance) {
  ASSERT_EQ(ours.positions.size(), oracle.positions.size());
  for (std::size_t v = 0; v < ours.positions.size(); ++v)
    EXPECT_EQ(ours.positions[v], oracle.positions[v]) << "vertex " << v;
  EXPECT_EQ(ours.face_offsets, oracle.face_offsets);
  EXPECT_EQ(ours.face_vertices, oracle.face_vertices);
  ASSERT_EQ(ours.face_colors.size(), oracle.face_colors.size());
  for (std::size_t f = 0; f < ours.face_colors.size(); ++f)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(ours.face_colors[f][k], oracle.face_colors[f][k], color_tolerance)
          << "face " << f << " component " << k;
}

/// The soup is the sample's (its positions, faces and, when asked, its colours).
void expect_sample_soup(const PolygonSoup& soup, const SoupSample& s, ColorText colors) {
  ASSERT_EQ(soup.positions, s.positions);
  ASSERT_EQ(soup.face_count(), s.faces.size());
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    const auto face = soup.face(f);
    EXPECT_EQ(std::vector<int>(face.begin(), face.end()), s.faces[f]) << "face " << f;
  }
  if (colors == ColorText::none) {
    EXPECT_TRUE(soup.face_colors.empty());
    return;
  }
  ASSERT_EQ(soup.face_colors.size(), s.faces.size());
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (int k = 0; k < 4; ++k) {
      const float expected = k == 3 && colors == ColorText::rgb_ints
                                 ? 1.0f
                                 : static_cast<float>(s.colors[f][k]) / 255.0f;
      EXPECT_NEAR(soup.face_colors[f][k], expected, 1e-6f) << "face " << f << " component " << k;
    }
}

// --- the oracle --------------------------------------------------------------------------------

TEST(OffPlyReaders, OffGivesTheSameSoupAsOpenMeshsReader) {
  TempDir dir;
  const SoupSample s = mixed_polygons();
  struct Case {
    const char* name;
    std::string text;
    ColorText colors;
  };
  // OpenMesh reads face colours only after a C in the keyword
  const Case cases[] = {
      {"plain.off", off_text(s, "OFF", "", ColorText::none), ColorText::none},
      {"rgb.off", off_text(s, "COFF", "", ColorText::rgb_ints), ColorText::rgb_ints},
      {"rgba.off", off_text(s, "COFF", "", ColorText::rgba_ints), ColorText::rgba_ints},
      {"floats.off", off_text(s, "COFF", "", ColorText::rgba_floats), ColorText::rgba_floats},
      {"normals.off", off_text(s, "NOFF", " 0 0 1", ColorText::none), ColorText::none},
      {"vertex_colors.off", off_text(s, "CNOFF", " 0 0 1 255 128 0", ColorText::rgb_ints),
       ColorText::rgb_ints},
      {"texcoords.off", off_text(s, "STOFF", " 0.25 0.5", ColorText::none), ColorText::none},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto file = dir.write(c.name, c.text);
    const PolygonSoup ours = read_polygon_soup(file);
    expect_sample_soup(ours, s, c.colors);
    expect_same_soup(ours, read_polygon_soup_with_openmesh(file), 0.0f);
  }
}

TEST(OffPlyReaders, PlyGivesTheSameSoupAsOpenMeshsReader) {
  TempDir dir;
  const SoupSample s = mixed_polygons();
  std::vector<std::pair<std::string, PlyLayout>> layouts;
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    PlyLayout plain;
    plain.format = format;
    PlyLayout colored = plain;
    colored.colors = true;
    PlyLayout rgba = colored;
    rgba.alpha = true;
    PlyLayout rich = colored;  // doubles, normals, unsigned indices named vertex_index, an element
    rich.doubles = rich.normals = true;
    rich.index_type = "uint";
    rich.list_name = "vertex_index";
    rich.extra_element = true;
    for (const auto& [what, l] : {std::pair{"plain", plain}, std::pair{"colored", colored},
                                  std::pair{"rgba", rgba}, std::pair{"rich", rich}})
      layouts.emplace_back(std::string(format) + "_" + what + ".ply", l);
  }
  for (const auto& [name, layout] : layouts) {
    SCOPED_TRACE(name);
    const auto file = dir.write(name, ply_text(s, layout));
    const PolygonSoup ours = read_polygon_soup(file);
    expect_sample_soup(ours, s,
                       !layout.colors ? ColorText::none
                       : layout.alpha ? ColorText::rgba_ints
                                      : ColorText::rgb_ints);
    expect_same_soup(ours, read_polygon_soup_with_openmesh(file), 0.0f);
  }
}

TEST(OffPlyReaders, PlyFloatColoursAreKeptWhereOpenMeshRoundsThemToBytes) {
  TempDir dir;
  const auto file = dir.write("float_colors.ply",
                              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nelement face 1\n"
                              "property list uchar int vertex_indices\nproperty float red\n"
                              "property float green\nproperty float blue\nproperty float alpha\n"
                              "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0.5 0.25 1 0.1\n");
  const PolygonSoup ours = read_polygon_soup(file);
  ASSERT_EQ(ours.face_colors.size(), 1u);
  EXPECT_EQ(ours.face_colors[0], glm::vec4(0.5f, 0.25f, 1.0f, 0.1f));
  expect_same_soup(ours, read_polygon_soup_with_openmesh(file), 1.0f / 255.0f);
}

// --- what OpenMesh does not read (right) -------------------------------------------------------

TEST(OffPlyReaders, OffCommentsBlankLinesAndCountsOnTheKeywordLine) {
  TempDir dir;
  const SoupSample s = mixed_polygons();
  const std::string plain = off_text(s, "OFF", "", ColorText::none);
  // the same file with a comment after every line, blank lines and the counts after the keyword
  std::string commented = "# made by hand\n\nOFF 12 7 0 # counts\n";
  std::size_t line_start = plain.find('\n', plain.find('\n') + 1) + 1;  // after the counts line
  for (std::size_t end; (end = plain.find('\n', line_start)) != std::string::npos;
       line_start = end + 1)
    commented += "\t" + plain.substr(line_start, end - line_start) + "  # a comment\n\n";
  const PolygonSoup soup = read_polygon_soup(dir.write("commented.off", commented));
  expect_sample_soup(soup, s, ColorText::none);
  expect_same_soup(soup, read_polygon_soup_with_openmesh(dir.write("plain.off", plain)), 0.0f);
}

TEST(OffPlyReaders, OffFaceColoursNeedNoC) {
  TempDir dir;
  const SoupSample s = mixed_polygons();
  for (const auto colors : {ColorText::rgb_ints, ColorText::rgba_ints, ColorText::rgba_floats}) {
    SCOPED_TRACE(static_cast<int>(colors));
    expect_sample_soup(read_polygon_soup(dir.write("colors.off", off_text(s, "OFF", "", colors))),
                       s, colors);
  }
  // a colour map index is no colour; a face without one, among faces with one, is opaque white
  const PolygonSoup soup =
      read_polygon_soup(dir.write("some.off",
                                  "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 7\n3 0 2 3\n"
                                  "3 1 2 3 0 0.5 1\n"));
  ASSERT_EQ(soup.face_colors.size(), 3u);
  EXPECT_EQ(soup.face_colors[0], glm::vec4(1.0f));
  EXPECT_EQ(soup.face_colors[1], glm::vec4(1.0f));
  EXPECT_EQ(soup.face_colors[2], glm::vec4(0.0f, 0.5f, 1.0f, 1.0f));
}

TEST(OffPlyReaders, HomogeneousAndDimensionedOff) {
  TempDir dir;
  const PolygonSoup w =
      read_polygon_soup(dir.write("w.off", "4OFF\n3 1 0\n0 0 0 2\n2 0 0 2\n0 6 0 -2\n3 0 1 2\n"));
  EXPECT_EQ(w.positions,
            (std::vector<glm::vec3>{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, -3.0f, 0.0f}}));
  const PolygonSoup n =
      read_polygon_soup(dir.write("n.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n"));
  EXPECT_EQ(n.face_vertices, (std::vector<std::uint32_t>{2, 1, 0}));
  EXPECT_EQ(n.positions[2], glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(OffPlyReaders, PlyWhatOpenMeshDoesNotReadRight) {
  TempDir dir;
  const std::string vertex_header =
      "element vertex 3\nproperty short x\nproperty float y\nproperty double z\n"
      "property list uchar float uv\n";
  const std::string face_header =
      "element face 2\nproperty list ushort uint vertex_indices\nproperty list uchar float "
      "texcoord\nproperty int red\nproperty int green\nproperty int blue\n";
  // faces before vertices, a list on the vertices, a ushort list length, integer colours
  std::string binary =
      "ply\nformat binary_big_endian 1.0\n" + face_header + vertex_header + "end_header\n";
  for (const auto& face : {std::vector<std::uint32_t>{0, 1, 2}, {2, 1, 0}}) {
    append_binary<std::uint16_t>(binary, 3, true);
    for (const auto v : face) append_binary<std::uint32_t>(binary, v, true);
    append_binary<std::uint8_t>(binary, 0, true);
    for (const int c : {255, 0, 51}) append_binary<std::int32_t>(binary, c, true);
  }
  for (const int v : {0, 1, 2}) {
    append_binary<std::int16_t>(binary, static_cast<std::int16_t>(-v), true);
    append_binary<float>(binary, 0.5f * static_cast<float>(v), true);
    append_binary<double>(binary, 0.1, true);
    append_binary<std::uint8_t>(binary, 2, true);
    append_binary<float>(binary, 0.0f, true);
    append_binary<float>(binary, 1.0f, true);
  }
  // the same in ASCII, the values spread over lines as they come
  const std::string ascii = "ply\nformat ascii 1.0\n" + face_header + vertex_header +
                            "end_header\n3 0 1 2 0 255 0 51 3 2\n1 0 0 255 0 51\n"
                            "0 0 0.1 2 0 1\n-1 0.5 0.1 2 0 1 -2 1 0.1\n2 0 1\n";
  for (const auto& [name, text] :
       {std::pair{"binary.ply", binary}, std::pair{"ascii.ply", ascii}}) {
    SCOPED_TRACE(name);
    const PolygonSoup soup = read_polygon_soup(dir.write(name, text));
    EXPECT_EQ(soup.positions, (std::vector<glm::vec3>{
                                  {0.0f, 0.0f, 0.1f}, {-1.0f, 0.5f, 0.1f}, {-2.0f, 1.0f, 0.1f}}));
    EXPECT_EQ(soup.face_vertices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
    ASSERT_EQ(soup.face_colors.size(), 2u);
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(soup.face_colors[1][c], glm::vec4(1.0f, 0.0f, 0.2f, 1.0f)[c], 1e-6f);
  }
}

TEST(OffPlyReaders, ColouredMeshesWrittenByTheExporterReadBack) {
  TempDir dir;
  GMap cube = make_box_surface({});
  auto color = cube.add_attribute<glm::vec4>(kFace, kColorAttribute);
  int k = 0;
  foreach_cell(cube, kFace, [&](Dart f) {
    color[f] = glm::vec4(static_cast<float>(k) / 5.0f, 1.0f, 0.0f, k % 2 ? 0.6f : 1.0f);
    ++k;
  });
  for (const char* name : {"cube.off", "cube.ply"}) {
    SCOPED_TRACE(name);
    export_surface_mesh(cube, dir.file(name));
    const PolygonSoup ours = read_polygon_soup(dir.file(name));
    EXPECT_EQ(ours.face_count(), 6u);
    ASSERT_EQ(ours.face_colors.size(), 6u);
    std::multiset<int> alphas;
    for (const auto& c : ours.face_colors) alphas.insert(static_cast<int>(c.a * 255.0f + 0.5f));
    EXPECT_EQ(alphas, (std::multiset<int>{153, 153, 153, 255, 255, 255}));
    expect_same_soup(ours, read_polygon_soup_with_openmesh(dir.file(name)), 0.0f);
  }
}

// --- refusals ----------------------------------------------------------------------------------

TEST(OffPlyReaders, OffRefusalsNameTheLineAndWhatWasExpected) {
  TempDir dir;
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const std::string padding = "# " + std::string(40, '-') + "\n";  // bytes for the count check
  const std::pair<std::string, const char*> cases[] = {
      {"OFF\n2147483648 1 0\n0 0 0\n3 0 1 2\n",
       ":2: the header claims 2147483648 vertices and 1 faces, more than the 14 bytes after it"},
      {"OFF\n4 99999999999999999999999 0\n" + square, "vertices and 18446744073709551615 faces"},
      {"XOFF\n4 1 0\n" + square, ":1: expected the keyword [ST][C][N][4][n]OFF, found 'XOFF'"},
      {"COFF#3)1vvvv \xc5---  1 2\n", ":1: the file ends before the vertex count"},
      {"OFF\n8 six 12\n", ":2: expected the face count after OFF, found 'six'"},
      {"nOFF\n3 4\n", ":2: the file ends before the face count (nOFF, then the dimension,"},
      {"nOFF\n4 4 1 0\n", ":2: vertices of dimension 4: only 3 coordinates per vertex are read"},
      {"OFF BINARY\n", ":1: binary OFF is not read"},
      {"OFF\n4 1 0 x\n" + square, ":2: expected the end of the line after the edge count"},
      {"OFF\n4 0 0\n" + square, "the file has no face"},
      {"OFF\n4 1 0\n0 0 0\n1 nan 0\n1 1 0\n0 1 0\n3 0 1 2\n",
       ":4: expected y as a finite number, found 'nan'"},
      {"OFF\n4 1 0\n0 0 0\n1 0 -inf\n1 1 0\n0 1 0\n3 0 1 2\n", ":4: expected z as a finite number"},
      {"OFF\n4 1 0\n0 0 0 1 0x\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n",
       ":3: expected a number after x y z (a normal, a colour or texture coordinates), found '0x'"},
      {"4OFF\n4 1 0\n0 0 0 0\n1 0 0 1\n1 1 0 1\n0 1 0 1\n3 0 1 2\n", ":3: a vertex with w = 0"},
      {"OFF\n4 1 0\n" + square + "3 0 1 4\n", ":7: vertex 4 does not exist (the file has 4)"},
      {"OFF\n4 1 0\n" + square + "3 0 1 -2\n", ":7: expected a vertex index, found '-2'"},
      {"OFF\n4 1 0\n" + square + "2 0 1\n" + padding,
       ":7: a face needs at least 3 vertices, this one has 2"},
      {"OFF\n4 1 0\n" + square + "4 0 1 2\n", ":7: expected 4 vertex indices, found 3"},
      // the line of fuzz finding mesh_off-out-of-memory-2: OpenMesh asked for 2 GB
      {"OFF\n4 1 0\n" + square + "2147483647 0 1 2 3\n",
       ":7: expected 2147483647 vertex indices, found 4"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2 255 300 0\n",
       ":7: expected a colour of integers from 0 to 255 or of numbers from 0 to 1, found '300'"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2 1 0.5 1.5\n", "found '1.5'"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2 255 0\n", ":7: a colour of 2 numbers"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2 255 0 0 255 3\n",
       ":7: expected at most a colour (1, 3 or 4 numbers) after the vertex indices, found '3'"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2 red\n", ":7: expected a colour map index"},
      {"OFF\n4 2 0\n" + square + "3 0 1 2\n" + padding,
       ":8: the header claims 2 faces, the file ends after 1"},
      {"OFF\n5 1 0\n" + square + padding,
       ":7: the header claims 5 vertices, the file ends after 4"},
      {"OFF\n4 1 0\n" + square + "3 0 1 2\n3 0 2 3\n",
       ":8: expected the end of the file after the header's 1 faces, found '3'"},
  };
  for (const auto& [text, message] : cases)
    test::expect_import_refused(dir, "bad.off", text, message);
}

TEST(OffPlyReaders, PlyRefusalsNameTheLineOrByteAndWhatWasExpected) {
  TempDir dir;
  const std::string vertex =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string ascii = "ply\nformat ascii 1.0\n";
  const std::string header = ascii + vertex + face + "end_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  std::string binary_vertices;
  for (const float v : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f})
    append_binary(binary_vertices, v, false);
  const std::string binary =
      "ply\nformat binary_little_endian 1.0\n" + vertex + face + "end_header\n" + binary_vertices;
  auto binary_face = [&](std::uint8_t n, std::initializer_list<std::int32_t> indices) {
    std::string out = binary;
    append_binary(out, n, false);
    for (const auto i : indices) append_binary(out, i, false);
    return out;
  };
  std::string colored_binary = "ply\nformat binary_little_endian 1.0\n" + vertex + face +
                               "property uchar red\nproperty uchar green\nproperty uchar blue\n" +
                               "end_header\n" + binary_vertices;
  append_binary<std::uint8_t>(colored_binary, 3, false);
  for (const std::int32_t i : {0, 1, 2}) append_binary(colored_binary, i, false);
  colored_binary += std::string("\xff\x80\x00", 3);
  const std::pair<std::string, const char*> cases[] = {
      // the header
      {"plx\nend_header\n", ":1: expected 'ply', found 'plx'"},
      {ascii + "element vertex 8\nproperty float x\n", ":4: the header has no end_header line"},
      {ascii + "element vertex 8\nprply\nend_header\n", ":4: 'prply' is not a header keyword"},
      {ascii + "element vertex 8\nelement face six\nend_header\n",
       ":4: expected 'element NAME COUNT'"},
      // the header of fuzz finding mesh_ply-timeout-2: OpenMesh's reader went on past 10 s
      {ascii + vertex + "element face 6\nproperty list uchar ilue\nend_header\n",
       ":8: 'ilue' is not a PLY type (char, uchar, short, ushort, int, uint, float, double"},
      {ascii + vertex + "element face 1\nproperty list float int vertex_indices\nend_header\n",
       ":8: a list's length has an integer type, not float"},
      {ascii + "property float x\n", ":3: a property before the first element"},
      {ascii + vertex + "element face 1\nproperty list uchar int\nend_header\n",
       ":8: expected 'property TYPE NAME' or 'property list LENGTH_TYPE ITEM_TYPE NAME'"},
      {"ply\n" + vertex + face + "end_header\n", ":8: the header has no format line"},
      {"ply\nformat ascii 2.0\n", ":2: expected the format's version 1.0, found '2.0'"},
      {"ply\nformat text 1.0\n", ":2: expected the format ascii, binary_little_endian or"},
      {header.substr(0, header.size() - 1) + " now\n", ":9: expected nothing after end_header"},
      {ascii + "element vertex 3\nproperty float x\nproperty float y\n" + face + "end_header\n",
       ":3: element vertex has no property z"},
      {ascii + vertex + "element face 1\nproperty list uchar int corners\nend_header\n",
       ":7: element face has no list property vertex_indices (or vertex_index)"},
      {ascii + vertex + "element face 1\nproperty list uchar float vertex_indices\nend_header\n",
       ":7: face property vertex_indices is not a list of an integer type"},
      {ascii + vertex + face + vertex + "end_header\n", ":9: a second 'vertex' element"},
      {ascii + vertex + "element face 0\nproperty list uchar int vertex_indices\nend_header\n" +
           vertices,
       "the file has no face"},
      // counts and lengths against the file's size
      {ascii + "element vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\n" +
           face + "end_header\n0 0 0\n3 0 0 0\n",
       ":3: the header claims 2000000000 vertex elements, more than the body can hold (14 bytes"},
      {header + vertices + "2000000000 0 1 2\n",
       ":13: face 0: expected a uchar, found '2000000000'"},
      {ascii + vertex + "element face 1\nproperty list int int vertex_indices\nend_header\n" +
           vertices + "2000000000 0 1 2\n",
       ":13: face 0: a list of 2000000000 items with 6 bytes of the file left"},
      {binary_face(200, {0, 1, 2}),
       "face 0 (byte 205): a list of 200 items of 4 bytes with 12 bytes of the file left"},
      // the body
      {header + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
       ":11: vertex 1: expected a float, found 'zero'"},
      {header + "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", ":11: vertex 1: x, y and z must be finite"},
      {header + vertices + "3 0 1 3\n", ":13: face 0: vertex 3 does not exist (the file has 3)"},
      {header + vertices + "3 0 -1 2\n", ":13: face 0: vertex -1 does not exist"},
      {header + vertices + "2 0 1\n",
       ":13: face 0: a face needs at least 3 vertices, this one has 2"},
      {header + vertices + "3 0 1\n",
       ":13: face 0: a list of 3 items with 4 bytes of the file left"},
      {header + vertices + "3 0 1" + std::string(8, ' ') + "\n",
       ":13: face 0: the file ends where an int was expected"},
      {header + vertices + "3 0 1 2 3\n",
       ":13: expected the end of the file after the last element, found '3'"},
      {header + vertices + "3 0 1 2.0\n", ":13: face 0: expected an int, found '2.0'"},
      {ascii + vertex + face +
           "property uchar red\nproperty uchar green\nproperty float blue\n"
           "end_header\n" +
           vertices + "3 0 1 2 255 0 1.5\n",
       ":16: face 0: a colour component of a float type lies in 0 to 1, found 1.5"},
      {ascii + vertex + face +
           "property int red\nproperty int green\nproperty int blue\n"
           "end_header\n" +
           vertices + "3 0 1 2 256 0 1\n",
       ":16: face 0: a colour component of an integer type lies in 0 to 255, found 256"},
      {binary_face(3, {0, 1, 3}), "face 0 (byte 214): vertex 3 does not exist (the file has 3)"},
      {binary_face(3, {0, 1}), "face 0 (byte 205): a list of 3 items of 4 bytes with 8 bytes"},
      {colored_binary.substr(0, colored_binary.size() - 1),
       "face 0 (byte 280): the file ends where a uchar was expected"},
      {binary_face(3, {0, 1, 2}) + "xy", "2 bytes after the last element (byte 218)"},
      {binary.substr(0, binary.size() - 2),
       ":3: the header claims 3 vertex elements, more than the body can hold (34 bytes, 12 for"},
  };
  for (const auto& [text, message] : cases)
    test::expect_import_refused(dir, "bad.ply", text, message);
  // NaN in a binary position
  std::string nan = binary;
  std::memcpy(nan.data() + nan.size() - 4, "\x00\x00\xc0\x7f", 4);
  append_binary<std::uint8_t>(nan, 3, false);
  for (const std::int32_t i : {0, 1, 2}) append_binary(nan, i, false);
  test::expect_import_refused(dir, "nan.ply", nan,
                              "vertex 2 (byte 201): x, y and z must be finite");
}

// --- a large file ------------------------------------------------------------------------------

// How fast is a benchmark's business (a 1000 x 1000 grid: about 185 ms here, OpenMesh 200 ms, in
// design note 0028); this checks that a large body is read whole and in order.
TEST(OffPlyReaders, ALargeBinaryPlyIsReadWholeInOrder) {
  TempDir dir;
  constexpr int kSide = 300;  // 300 x 300 vertices, 299 x 299 quads
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                    std::to_string(kSide * kSide) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string((kSide - 1) * (kSide - 1)) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  ply.reserve(ply.size() + 12u * kSide * kSide + 17u * (kSide - 1) * (kSide - 1));
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x)
      for (const float v : {static_cast<float>(x), static_cast<float>(y), 0.25f})
        append_binary(ply, v, false);
  for (int y = 0; y + 1 < kSide; ++y)
    for (int x = 0; x + 1 < kSide; ++x) {
      append_binary<std::uint8_t>(ply, 4, false);
      for (const int v :
           {y * kSide + x, y * kSide + x + 1, (y + 1) * kSide + x + 1, (y + 1) * kSide + x})
        append_binary<std::int32_t>(ply, v, false);
    }
  const PolygonSoup soup = read_polygon_soup(dir.write("grid.ply", ply));
  EXPECT_EQ(soup.positions.size(), std::size_t{kSide} * kSide);
  EXPECT_EQ(soup.face_count(), std::size_t{kSide - 1} * (kSide - 1));
  EXPECT_EQ(soup.positions.back(), glm::vec3(kSide - 1.0f, kSide - 1.0f, 0.25f));
  EXPECT_EQ(soup.face(soup.face_count() - 1)[2], std::uint32_t{kSide * kSide - 1});
}

}  // namespace
}  // namespace morphomap
