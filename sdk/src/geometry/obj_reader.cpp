// Wavefront OBJ read into a polygon soup by MorphoMap itself, not OpenMesh: the soup keeps what a
// user's mesh carries through a tear (per-corner texture coordinates and normals), every vertex in
// file order, and a malformed line is refused with its line number instead of reaching an
// assertion inside OpenMesh's reader (tests/fuzz: `f /21 3/1 7/1`).
#include "obj_reader.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "mesh_text.hpp"

namespace morphomap::geometry_detail {

namespace {

/// An OBJ index (1-based, or negative: counted back from the last element read so far) as a
/// 0-based index below `count`.
std::uint32_t resolve(MeshTextLines& lines, std::string_view text, std::size_t count,
                      const char* what, std::string_view corner) {
  long long i = 0;
  if (!parse_whole_word(text, i) || i == 0)
    lines.fail("face corner '" + std::string(corner) + "': expected a " + what +
               " index (1-based, or negative from the last), found '" + std::string(text) + "'");
  const long long zero_based = i > 0 ? i - 1 : static_cast<long long>(count) + i;
  if (zero_based < 0 || static_cast<unsigned long long>(zero_based) >= count)
    lines.fail("face corner '" + std::string(corner) + "': " + what + " " + std::to_string(i) +
               " does not exist (" + std::to_string(count) + " read so far)");
  return static_cast<std::uint32_t>(zero_based);
}

struct ObjState {
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec3> normals;
  bool corners_with_uv = false, corners_with_normal = false;
};

/// `v x y z`, then a w (not kept), a colour `r g b` (the common extension, as Blender, MeshLab and
/// ZBrush write it) or `r g b a`, each from 0 to 1. Vertices without a colour in a file that has
/// some are white.
void read_vertex(MeshTextLines& lines, PolygonSoup& soup) {
  const float x = lines.number("x"), y = lines.number("y"), z = lines.number("z");
  soup.positions.emplace_back(x, y, z);
  glm::vec4 tail(1.0f);
  std::array<std::string_view, 4> words;
  int n = 0;
  for (std::string_view w = lines.word(); !w.empty(); w = lines.word()) {
    if (n == 4)
      lines.fail("expected at most 4 numbers after x y z (a w, or a colour r g b [a]), found '" +
                 MeshTextLines::shown(w) + "' after them");
    if (!parse_whole_word(w, tail[n]) || !std::isfinite(tail[n]))
      lines.fail("expected a number after x y z (a w, or a colour r g b [a]), found '" +
                 MeshTextLines::shown(w) + "'");
    words[n++] = w;
  }
  if (n == 2)
    lines.fail("2 numbers after x y z: expected 1 (w) or a colour of 3 (r g b) or 4 (r g b a)");
  if (n < 3) return;
  for (int k = 0; k < n; ++k)
    if (!(tail[k] >= 0.0f && tail[k] <= 1.0f))
      lines.fail("a vertex colour's components lie in 0 to 1, found '" +
                 MeshTextLines::shown(words[k]) + "' (number " + std::to_string(k + 1) +
                 " after x y z)");
  soup.vertex_colors.resize(soup.positions.size() - 1, glm::vec4(1.0f));
  soup.vertex_colors.push_back(tail);
}

void read_face(MeshTextLines& lines, PolygonSoup& soup, ObjState& s) {
  std::size_t corners = 0;
  for (std::string_view corner = lines.word(); !corner.empty(); corner = lines.word()) {
    const std::size_t slash = corner.find('/');
    const std::string_view v = corner.substr(0, slash);
    soup.face_vertices.push_back(resolve(lines, v, soup.positions.size(), "vertex", corner));
    std::string_view t, n;
    if (slash != std::string_view::npos) {
      const std::string_view tail = corner.substr(slash + 1);
      const std::size_t second = tail.find('/');
      t = tail.substr(0, second);
      if (second != std::string_view::npos) n = tail.substr(second + 1);
    }
    soup.corner_uvs.push_back(
        t.empty() ? glm::vec2(0.0f) : s.uvs[resolve(lines, t, s.uvs.size(), "texture", corner)]);
    soup.corner_normals.push_back(
        n.empty() ? glm::vec3(0.0f)
                  : s.normals[resolve(lines, n, s.normals.size(), "normal", corner)]);
    s.corners_with_uv = s.corners_with_uv || !t.empty();
    s.corners_with_normal = s.corners_with_normal || !n.empty();
    ++corners;
  }
  if (corners < 3)
    lines.fail("a face needs at least 3 corners, this one has " + std::to_string(corners));
  soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
}

std::uint32_t name_index(std::vector<std::string>& names, std::string_view name) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<std::uint32_t>(k);
  names.emplace_back(name);
  return static_cast<std::uint32_t>(names.size() - 1);
}

}  // namespace

PolygonSoup read_obj_soup(std::string_view text, const std::string& source) {
  PolygonSoup soup;
  soup.source = source;
  ObjState state;
  MeshTextLines lines(text, source, /*hash_comments=*/true);
  std::uint32_t material = kNoMaterial;
  while (lines.next()) {
    const std::string_view keyword = lines.word();
    if (keyword == "v") {
      read_vertex(lines, soup);
    } else if (keyword == "vt") {
      const float u = lines.number("u");
      const std::string_view v = lines.word();
      float value = 0.0f;
      if (!v.empty() && (std::from_chars(v.data(), v.data() + v.size(), value).ec != std::errc() ||
                         !std::isfinite(value)))
        lines.fail("expected v as a finite number, found '" + std::string(v) + "'");
      state.uvs.emplace_back(u, value);
    } else if (keyword == "vn") {
      const float x = lines.number("x"), y = lines.number("y"), z = lines.number("z");
      state.normals.emplace_back(x, y, z);
    } else if (keyword == "f") {
      read_face(lines, soup, state);
      if (material != kNoMaterial || !soup.face_materials.empty()) {
        soup.face_materials.resize(soup.face_count() - 1, kNoMaterial);
        soup.face_materials.push_back(material);
      }
    } else if (keyword == "usemtl") {
      material = name_index(soup.material_names, lines.rest());
    } else if (keyword == "mtllib") {
      soup.material_library = std::string(lines.rest());
    }
    // o, g, s, l, p and unknown keywords carry nothing a surface keeps
  }
  if (!soup.face_materials.empty()) soup.face_materials.resize(soup.face_count(), kNoMaterial);
  if (!soup.vertex_colors.empty())
    soup.vertex_colors.resize(soup.positions.size(), glm::vec4(1.0f));
  if (!state.corners_with_uv) soup.corner_uvs.clear();
  if (!state.corners_with_normal) soup.corner_normals.clear();
  if (soup.face_count() == 0) throw MeshImportError(source + ": the file has no face");
  return soup;
}

PolygonSoup read_obj_file(const std::filesystem::path& file) {
  const MeshFileBytes bytes(file);
  return read_obj_soup(bytes.view(), file.string());
}

}  // namespace morphomap::geometry_detail
