// Geomview OFF read into a polygon soup by MorphoMap itself, not OpenMesh (docs/design/0028):
// OpenMesh's reader trusts what it reads (a face line claiming 2147483647 vertices made it ask for
// 2 GB, found by fuzzing), reads face colours only after a C in the keyword and stops at a
// comment. Here a vertex and a face are a line each, every count is checked against what the file
// can hold before anything is reserved by it, and a refusal names the line.
#include "off_reader.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "mesh_text.hpp"

namespace morphomap::geometry_detail {

namespace {

// The shortest vertex line ("0 0 0\n") and face line ("3 0 1 2\n"): a count cannot claim more
// lines than the bytes after the header hold at this rate.
constexpr std::uint64_t kOffVertexLineBytes = 6, kOffFaceLineBytes = 8;
const char* const kOffKeywordForm = "[ST][C][N][4][n]OFF";

struct OffKeyword {
  bool texture = false;      // ST: s t at the end of a vertex line
  bool colors = false;       // C: a colour after x y z (and the normal)
  bool normals = false;      // N: nx ny nz after x y z
  bool homogeneous = false;  // 4: x y z w
  bool dimension = false;    // n: the dimension comes before the counts
};

/// The keyword [ST][C][N][4][n]OFF. ST (texture coordinates), C (colours) and N (normals) say
/// what follows x y z on a vertex line; the colour is kept.
bool read_off_keyword(std::string_view w, OffKeyword& k) {
  k.texture = w.substr(0, 2) == "ST";
  if (k.texture) w.remove_prefix(2);
  k.colors = !w.empty() && w.front() == 'C';
  if (k.colors) w.remove_prefix(1);
  k.normals = !w.empty() && w.front() == 'N';
  if (k.normals) w.remove_prefix(1);
  k.homogeneous = !w.empty() && w.front() == '4';
  if (k.homogeneous) w.remove_prefix(1);
  k.dimension = !w.empty() && w.front() == 'n';
  if (k.dimension) w.remove_prefix(1);
  return w == "OFF";
}

/// Moves to the next line that is not blank once its comment is cut; false at the end.
bool next_off_line(MeshTextLines& lines) {
  while (lines.next())
    if (!lines.line_done()) return true;
  return false;
}

struct OffCounts {
  std::uint64_t vertices = 0, faces = 0;
};

/// The keyword, the dimension (nOFF) and the vertex, face and edge counts, on one line or several.
OffCounts read_off_header(MeshTextLines& lines, OffKeyword& keyword) {
  if (!next_off_line(lines))
    throw MeshImportError(lines.source() + ": the file is empty (expected the keyword " +
                          kOffKeywordForm + ")");
  const std::string_view word = lines.word();
  if (!read_off_keyword(word, keyword))
    lines.fail(std::string("expected the keyword ") + kOffKeywordForm + ", found '" +
               MeshTextLines::shown(word) + "'");
  const std::string name(word);
  std::string_view first = lines.word();
  if (first == "BINARY")
    lines.fail("binary OFF is not read (the ASCII form is; or export the mesh as binary PLY)");
  auto count = [&](const char* what) {
    const std::string_view w = first.empty() ? lines.word_across_lines() : first;
    first = {};
    std::uint64_t n = 0;
    if (w.empty())
      lines.fail("the file ends before " + std::string(what) + " (" + name + ", then" +
                 (keyword.dimension ? " the dimension," : "") +
                 " the vertex, face and edge counts)");
    if (!parse_count_word(w, n))
      lines.fail("expected " + std::string(what) + " after " + name + ", found '" +
                 MeshTextLines::shown(w) + "'");
    return n;
  };
  if (keyword.dimension)
    if (const std::uint64_t dimension = count("the dimension"); dimension != 3)
      lines.fail("vertices of dimension " + std::to_string(dimension) +
                 ": only 3 coordinates per vertex are read");
  OffCounts counts;
  counts.vertices = count("the vertex count");
  counts.faces = count("the face count");
  std::uint64_t edges = 0;  // optional, on the face count's line, not used
  if (const std::string_view w = lines.word(); !w.empty() && !parse_count_word(w, edges))
    lines.fail("expected the edge count or the end of the line after the face count, found '" +
               MeshTextLines::shown(w) + "'");
  if (!lines.line_done())
    lines.fail("expected the end of the line after the edge count, found '" +
               MeshTextLines::shown(lines.word()) + "'");
  return counts;
}

void check_off_counts(const MeshTextLines& lines, const OffCounts& c, std::uint64_t body) {
  const std::uint64_t room = body + 1;  // the last line needs no '\n'
  if (c.vertices > room / kOffVertexLineBytes || c.faces > room / kOffFaceLineBytes ||
      c.vertices * kOffVertexLineBytes + c.faces * kOffFaceLineBytes > room ||
      c.vertices >= std::numeric_limits<std::uint32_t>::max())
    lines.fail("the header claims " + std::to_string(c.vertices) + " vertices and " +
               std::to_string(c.faces) + " faces, more than the " + std::to_string(body) +
               " bytes after it can hold (a vertex line takes " +
               std::to_string(kOffVertexLineBytes) + " bytes at least, a face line " +
               std::to_string(kOffFaceLineBytes) + "): a broken or hostile header");
}

/// A face's or a vertex's colour: 3 or 4 integers from 0 to 255, or 3 or 4 numbers from 0 to 1.
glm::vec4 read_off_color(const MeshTextLines& lines, std::span<const std::string_view> words) {
  glm::vec4 c(1.0f);
  bool integers = true;
  for (std::size_t k = 0; k < words.size(); ++k) {
    int i = 0;
    integers = integers && parse_whole_word(words[k], i);
  }
  for (std::size_t k = 0; k < words.size(); ++k) {
    int i = 0;
    float f = 0.0f;
    if (integers && parse_whole_word(words[k], i) && i >= 0 && i <= 255)
      c[static_cast<int>(k)] = static_cast<float>(i) * (1.0f / 255.0f);
    else if (!integers && parse_whole_word(words[k], f) && f >= 0.0f && f <= 1.0f)
      c[static_cast<int>(k)] = f;
    else
      lines.fail("expected a colour of integers from 0 to 255 or of numbers from 0 to 1, found '" +
                 MeshTextLines::shown(words[k]) + "'");
  }
  return c;
}

/// x y z (x y z w for 4OFF, divided by w), then what the keyword announces: a normal (not kept),
/// a colour (kept in `color`; returns whether the line has one) and texture coordinates (not
/// kept). Many writers say C for face colours only: a C vertex line without a colour has none.
bool read_off_vertex(MeshTextLines& lines, const OffKeyword& keyword, glm::vec3& p,
                     glm::vec4& color) {
  const float x = lines.number("x"), y = lines.number("y"), z = lines.number("z");  // in order
  p = glm::vec3(x, y, z);
  if (keyword.homogeneous) {
    const float w = lines.number("w");
    if (w == 0.0f) lines.fail("a vertex with w = 0 (a point at infinity) has no position");
    p /= w;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      lines.fail("x / w, y / w or z / w is beyond a float");
  }
  std::array<std::string_view, 9> words;  // a normal, a colour and texture coordinates at most
  std::size_t n = 0;
  for (std::string_view w = lines.word(); !w.empty(); w = lines.word()) {
    double ignored = 0.0;
    if (!parse_whole_word(w, ignored))
      lines.fail(
          "expected a number after x y z (a normal, a colour or texture coordinates), found '" +
          MeshTextLines::shown(w) + "'");
    if (n < words.size()) words[n] = w;
    ++n;
  }
  const std::size_t normal = keyword.normals ? 3 : 0, others = normal + (keyword.texture ? 2 : 0);
  if (!keyword.colors || n < others + 3 || n > others + 4) return false;
  color =
      read_off_color(lines, std::span<const std::string_view>(words.data() + normal, n - others));
  return true;
}

/// `n i0 .. in-1`, then nothing, a colour map index (not kept) or a colour. Returns whether the
/// face has a colour (in `color`).
bool read_off_face(MeshTextLines& lines, PolygonSoup& soup, glm::vec4& color) {
  const std::string_view count = lines.word();
  std::uint64_t n = 0;
  if (!parse_count_word(count, n))
    lines.fail("expected a face's vertex count, found '" + MeshTextLines::shown(count) + "'");
  if (n < 3) lines.fail("a face needs at least 3 vertices, this one has " + std::to_string(n));
  const std::size_t vertices = soup.positions.size();
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::string_view w = lines.word();
    std::uint64_t index = 0;
    if (w.empty())
      lines.fail("expected " + std::to_string(n) + " vertex indices, found " + std::to_string(k));
    if (!parse_count_word(w, index))
      lines.fail("expected a vertex index, found '" + MeshTextLines::shown(w) + "'");
    if (index >= vertices)
      lines.fail("vertex " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(vertices) + ")");
    soup.face_vertices.push_back(static_cast<std::uint32_t>(index));
  }
  if (soup.face_vertices.size() >= std::numeric_limits<std::uint32_t>::max())
    lines.fail("more face corners than 32-bit offsets can count");
  soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
  std::array<std::string_view, 4> words;
  std::size_t found = 0;
  for (std::string_view w = lines.word(); !w.empty(); w = lines.word()) {
    if (found == words.size())
      lines.fail("expected at most a colour (1, 3 or 4 numbers) after the vertex indices, found '" +
                 MeshTextLines::shown(w) + "' after " + std::to_string(found));
    words[found++] = w;
  }
  std::uint64_t map_index = 0;
  if (found == 1 && !parse_count_word(words[0], map_index))
    lines.fail("expected a colour map index after the vertex indices, found '" +
               MeshTextLines::shown(words[0]) + "'");
  if (found == 2)
    lines.fail("a colour of 2 numbers: expected 1 (a colour map index), 3 (RGB) or 4 (RGBA)");
  if (found < 3) return false;
  color = read_off_color(lines, std::span<const std::string_view>(words.data(), found));
  return true;
}

}  // namespace

PolygonSoup read_off_soup(std::string_view text, const std::string& source) {
  PolygonSoup soup;
  soup.source = source;
  MeshTextLines lines(text, source, /*hash_comments=*/true);
  OffKeyword keyword;
  const OffCounts counts = read_off_header(lines, keyword);
  check_off_counts(lines, counts, text.size() - lines.next_offset());
  if (counts.faces == 0) throw MeshImportError(source + ": the file has no face");
  soup.positions.reserve(counts.vertices);
  for (std::uint64_t v = 0; v < counts.vertices; ++v) {
    if (!next_off_line(lines))
      lines.fail("the header claims " + std::to_string(counts.vertices) +
                 " vertices, the file ends after " + std::to_string(v));
    glm::vec3 p(0.0f);
    glm::vec4 color(1.0f);
    const bool colored = read_off_vertex(lines, keyword, p, color);
    soup.positions.push_back(p);
    if (!colored) continue;
    // vertices without a colour of their own are opaque white
    soup.vertex_colors.resize(v, glm::vec4(1.0f));
    soup.vertex_colors.push_back(color);
  }
  if (!soup.vertex_colors.empty()) soup.vertex_colors.resize(counts.vertices, glm::vec4(1.0f));
  soup.face_offsets.reserve(counts.faces + 1);
  soup.face_vertices.reserve(3 * counts.faces);
  for (std::uint64_t f = 0; f < counts.faces; ++f) {
    if (!next_off_line(lines))
      lines.fail("the header claims " + std::to_string(counts.faces) +
                 " faces, the file ends after " + std::to_string(f));
    glm::vec4 color(1.0f);
    if (!read_off_face(lines, soup, color)) continue;
    // faces without a colour of their own stay opaque white
    soup.face_colors.resize(f, glm::vec4(1.0f));
    soup.face_colors.push_back(color);
  }
  if (next_off_line(lines))
    lines.fail("expected the end of the file after the header's " + std::to_string(counts.faces) +
               " faces, found '" + MeshTextLines::shown(lines.word()) + "'");
  if (!soup.face_colors.empty()) soup.face_colors.resize(soup.face_count(), glm::vec4(1.0f));
  return soup;
}

PolygonSoup read_off_file(const std::filesystem::path& file) {
  const MeshFileBytes bytes(file);
  return read_off_soup(bytes.view(), file.string());
}

}  // namespace morphomap::geometry_detail
