// PLY read into a polygon soup by MorphoMap itself, not OpenMesh (docs/design/0028): OpenMesh's
// reader trusts the counts and list lengths a file states and went on for more than 10 s from a
// malformed list property (found by fuzzing). Here the header is checked line by line, every
// element count against the bytes of the body before anything is reserved by it, every list length
// against the bytes left, and a refusal names the line (header, ASCII body) or the byte (binary).
#include "ply_reader.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "mesh_text.hpp"

namespace morphomap::geometry_detail {

namespace {

// A header is short; a PLY's comments are not worth reading past this.
constexpr std::size_t kPlyHeaderBytes = 1 << 16;

enum class PlyType : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyTypeName {
  std::string_view name;
  PlyType type;
};
constexpr PlyTypeName kPlyTypeNames[] = {
    {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
    {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
    {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
    {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
    {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
    {"float64", PlyType::float64}};

unsigned ply_type_size(PlyType t) {
  constexpr unsigned kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kSizes[static_cast<unsigned>(t)];
}
bool ply_type_is_integer(PlyType t) {
  return t < PlyType::float32;
}
const char* ply_type_label(PlyType t) {
  constexpr const char* kLabels[] = {"char", "uchar", "short", "ushort",
                                     "int",  "uint",  "float", "double"};
  return kLabels[static_cast<unsigned>(t)];
}
/// "a float", "an int": a value of the type, in a message.
std::string a_ply_value_of(PlyType t) {
  const std::string label = ply_type_label(t);
  return (label[0] == 'i' ? "an " : "a ") + label;
}

enum class PlyRole : std::uint8_t { skip, x, y, z, red, green, blue, alpha, corners };
enum class PlyKind : std::uint8_t { other, vertex, face };
enum class PlyFormat : std::uint8_t { ascii, little_endian, big_endian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::uint8;  // a scalar's type, or a list's item type
  bool list = false;
  PlyType count_type = PlyType::uint8;
  PlyRole role = PlyRole::skip;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  // of its `element` line
  PlyKind kind = PlyKind::other;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::uint64_t vertices = 0, faces = 0;
  bool face_colors = false, vertex_colors = false;
};

[[noreturn]] void refuse_ply_line(const std::string& source, std::size_t line,
                                  const std::string& what) {
  throw MeshImportError(source + ":" + std::to_string(line) + ": " + what);
}

bool ply_type_named(std::string_view name, PlyType& type) {
  for (const auto& t : kPlyTypeNames)
    if (t.name == name) {
      type = t.type;
      return true;
    }
  return false;
}

PlyType ply_type_of_word(MeshTextLines& lines, std::string_view word) {
  PlyType t{};
  if (!ply_type_named(word, t))
    lines.fail("'" + MeshTextLines::shown(word) +
               "' is not a PLY type (char, uchar, short, ushort, int, uint, float, double, or "
               "int8 ... float64)");
  return t;
}

void read_ply_property(MeshTextLines& lines, PlyHeader& h) {
  if (h.elements.empty()) lines.fail("a property before the first element");
  PlyProperty p;
  const std::string_view type = lines.word();
  if (type == "list") {
    p.list = true;
    p.count_type = ply_type_of_word(lines, lines.word());
    if (!ply_type_is_integer(p.count_type))
      lines.fail(std::string("a list's length has an integer type, not ") +
                 ply_type_label(p.count_type));
  }
  p.type = ply_type_of_word(lines, p.list ? lines.word() : type);
  p.name = std::string(lines.word());
  if (p.name.empty() || !lines.line_done())
    lines.fail("expected 'property TYPE NAME' or 'property list LENGTH_TYPE ITEM_TYPE NAME'");
  h.elements.back().properties.push_back(std::move(p));
}

void read_ply_element(MeshTextLines& lines, PlyHeader& h) {
  PlyElement e;
  e.name = std::string(lines.word());
  const std::string_view count = lines.word();
  if (e.name.empty() || !parse_count_word(count, e.count) || !lines.line_done())
    lines.fail("expected 'element NAME COUNT'");
  e.line = lines.line_number();
  e.kind = e.name == "vertex" ? PlyKind::vertex : e.name == "face" ? PlyKind::face : PlyKind::other;
  for (const auto& other : h.elements)
    if (e.kind != PlyKind::other && other.name == e.name)
      lines.fail("a second '" + e.name + "' element (the first is on line " +
                 std::to_string(other.line) + ")");
  h.elements.push_back(std::move(e));
}

void read_ply_format(MeshTextLines& lines, PlyHeader& h, bool& seen) {
  const std::string_view format = lines.word(), version = lines.word();
  if (seen) lines.fail("a second format line");
  seen = true;
  if (format == "ascii")
    h.format = PlyFormat::ascii;
  else if (format == "binary_little_endian")
    h.format = PlyFormat::little_endian;
  else if (format == "binary_big_endian")
    h.format = PlyFormat::big_endian;
  else
    lines.fail("expected the format ascii, binary_little_endian or binary_big_endian, found '" +
               MeshTextLines::shown(format) + "'");
  if (version != "1.0" || !lines.line_done())
    lines.fail("expected the format's version 1.0, found '" + MeshTextLines::shown(version) + "'");
}

PlyProperty* find_ply_property(PlyElement& e, std::string_view name) {
  for (auto& p : e.properties)
    if (p.name == name) return &p;
  return nullptr;
}

/// A colour is red, green and blue (and alpha), each a number; otherwise the element has none.
bool assign_ply_color_roles(PlyElement& e) {
  PlyProperty* rgb[] = {find_ply_property(e, "red"), find_ply_property(e, "green"),
                        find_ply_property(e, "blue")};
  PlyProperty* alpha = find_ply_property(e, "alpha");
  if (!(rgb[0] && rgb[1] && rgb[2] && !rgb[0]->list && !rgb[1]->list && !rgb[2]->list))
    return false;
  rgb[0]->role = PlyRole::red;
  rgb[1]->role = PlyRole::green;
  rgb[2]->role = PlyRole::blue;
  if (alpha && !alpha->list) alpha->role = PlyRole::alpha;
  return true;
}

/// The roles of the vertex element's x, y, z and colour and of the face element's index list and
/// colour.
void assign_ply_roles(const std::string& source, PlyHeader& h) {
  for (auto& e : h.elements) {
    auto find = [&](std::string_view name) { return find_ply_property(e, name); };
    if (e.kind == PlyKind::vertex) {
      h.vertices = e.count;
      const PlyRole roles[] = {PlyRole::x, PlyRole::y, PlyRole::z};
      const char* names[] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        PlyProperty* p = find(names[k]);
        if (!p && e.count > 0)
          refuse_ply_line(source, e.line,
                          std::string("element vertex has no property ") + names[k]);
        if (p && p->list)
          refuse_ply_line(source, e.line,
                          std::string("vertex property ") + names[k] + " is a list, not a number");
        if (p) p->role = roles[k];
      }
      h.vertex_colors = assign_ply_color_roles(e);
    } else if (e.kind == PlyKind::face) {
      h.faces = e.count;
      PlyProperty* corners = find("vertex_indices");
      if (!corners) corners = find("vertex_index");
      if (!corners && e.count > 0)
        refuse_ply_line(source, e.line,
                        "element face has no list property vertex_indices (or vertex_index)");
      if (corners && (!corners->list || !ply_type_is_integer(corners->type)))
        refuse_ply_line(source, e.line,
                        "face property " + corners->name + " is not a list of an integer type");
      if (corners) corners->role = PlyRole::corners;
      h.face_colors = assign_ply_color_roles(e);
    }
  }
}

/// Every element's count against the bytes of the body: an element takes at least its scalars'
/// and list lengths' sizes (binary) or two characters a property (ASCII: a digit and a blank).
void check_ply_counts(const std::string& source, const PlyHeader& h, std::uint64_t body) {
  std::uint64_t left = h.format == PlyFormat::ascii ? body + 1 : body;
  for (const auto& e : h.elements) {
    std::uint64_t least = 0;
    for (const auto& p : e.properties)
      least += h.format == PlyFormat::ascii ? 2 : ply_type_size(p.list ? p.count_type : p.type);
    if (least == 0) continue;  // no properties: nothing to read, whatever the count
    if (e.count > left / least)
      refuse_ply_line(source, e.line,
                      "the header claims " + std::to_string(e.count) + " " + e.name +
                          " elements, more than the body can hold (" + std::to_string(body) +
                          " bytes, " + std::to_string(least) +
                          " for each element at least): a broken or hostile header");
    left -= e.count * least;
  }
  if (h.vertices >= std::numeric_limits<std::uint32_t>::max() ||
      h.faces >= std::numeric_limits<std::uint32_t>::max())
    throw MeshImportError(source + ": more vertices or faces than 32-bit indices can address");
}

PlyHeader read_ply_header(MeshTextLines& lines) {
  PlyHeader h;
  if (!lines.next()) throw MeshImportError(lines.source() + ": the file is empty (expected 'ply')");
  const std::string_view magic = lines.word();
  if (magic != "ply" || !lines.line_done())
    lines.fail("expected 'ply', found '" + MeshTextLines::shown(magic) + "'");
  bool format_seen = false;
  for (;;) {
    if (lines.next_offset() >= kPlyHeaderBytes || !lines.next())
      lines.fail("the header has no end_header line in the file's first " +
                 std::to_string(kPlyHeaderBytes) + " bytes");
    const std::string_view keyword = lines.word();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!lines.line_done()) lines.fail("expected nothing after end_header");
      break;
    }
    if (keyword == "format")
      read_ply_format(lines, h, format_seen);
    else if (keyword == "element")
      read_ply_element(lines, h);
    else if (keyword == "property")
      read_ply_property(lines, h);
    else
      lines.fail("'" + MeshTextLines::shown(keyword) +
                 "' is not a header keyword (format, element, property, comment, obj_info, "
                 "end_header)");
  }
  if (!format_seen) lines.fail("the header has no format line");
  return h;
}

/// A value as a message shows it: the shortest text that reads back to it.
std::string ply_value_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 0x1p62)
    return std::to_string(static_cast<std::int64_t>(v));
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

/// The values of an ASCII body, one word after another (lines do not matter).
class PlyAsciiValues {
 public:
  explicit PlyAsciiValues(MeshTextLines& lines) : lines_(lines) {}

  void at(const PlyElement& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
  }
  double value(PlyType t) {
    const std::string_view w = lines_.word_across_lines();
    if (w.empty()) fail("the file ends where " + a_ply_value_of(t) + " was expected");
    bool ok = false;
    double v = 0.0;
    if (ply_type_is_integer(t)) {
      std::int64_t i = 0;
      const unsigned bits = 8 * ply_type_size(t);
      const bool is_signed = t == PlyType::int8 || t == PlyType::int16 || t == PlyType::int32;
      const std::int64_t low = is_signed ? -(std::int64_t{1} << (bits - 1)) : 0;
      const std::int64_t high =
          is_signed ? (std::int64_t{1} << (bits - 1)) - 1 : (std::int64_t{1} << bits) - 1;
      ok = parse_whole_word(w, i) && i >= low && i <= high;
      v = static_cast<double>(i);
    } else if (t == PlyType::float32) {
      float f = 0.0f;
      ok = parse_whole_word(w, f);
      v = f;
    } else {
      ok = parse_whole_word(w, v);
    }
    if (!ok) fail("expected " + a_ply_value_of(t) + ", found '" + MeshTextLines::shown(w) + "'");
    return v;
  }
  std::uint64_t list_length(PlyType count_type, PlyType) {
    const double n = value(count_type);
    const std::uint64_t left = lines_.bytes_left();
    if (n < 0.0 || n > static_cast<double>((left + 1) / 2))
      fail("a list of " + ply_value_text(n) + " items with " + std::to_string(left) +
           " bytes of the file left");
    return static_cast<std::uint64_t>(n);
  }
  void skip(std::uint64_t n, PlyType item) {
    for (std::uint64_t k = 0; k < n; ++k) value(item);
  }
  [[noreturn]] void fail(const std::string& what) const {
    lines_.fail(element_->name + " " + std::to_string(index_) + ": " + what);
  }
  void finish() {
    if (const std::string_view w = lines_.word_across_lines(); !w.empty())
      lines_.fail("expected the end of the file after the last element, found '" +
                  MeshTextLines::shown(w) + "'");
  }

 private:
  MeshTextLines& lines_;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

/// A value of type T at p, its bytes reversed first when the file's order is not the machine's.
template <class T>
T load_ply_scalar(const unsigned char* p, bool swap) {
  using Bits = std::conditional_t<
      sizeof(T) == 1, std::uint8_t,
      std::conditional_t<sizeof(T) == 2, std::uint16_t,
                         std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
  Bits bits;
  std::memcpy(&bits, p, sizeof(T));
  if constexpr (sizeof(T) == 2) {
    if (swap) bits = __builtin_bswap16(bits);
  } else if constexpr (sizeof(T) == 4) {
    if (swap) bits = __builtin_bswap32(bits);
  } else if constexpr (sizeof(T) == 8) {
    if (swap) bits = __builtin_bswap64(bits);
  }
  return std::bit_cast<T>(bits);
}

/// The values of a binary body, each of its type's size, in the file's byte order.
class PlyBinaryValues {
 public:
  PlyBinaryValues(std::string_view bytes, std::size_t body, PlyFormat format,
                  const std::string& source)
      : data_(reinterpret_cast<const unsigned char*>(bytes.data())),
        size_(bytes.size()),
        at_(body),
        swap_((format == PlyFormat::little_endian) != (std::endian::native == std::endian::little)),
        source_(source) {}

  void at(const PlyElement& e, std::uint64_t index) {
    element_ = &e;
    index_ = index;
  }
  double value(PlyType t) {
    const unsigned n = ply_type_size(t);
    value_at_ = at_;
    if (size_ - at_ < n) fail("the file ends where " + a_ply_value_of(t) + " was expected");
    const unsigned char* p = data_ + at_;
    at_ += n;
    switch (t) {
      case PlyType::int8:
        return load_ply_scalar<std::int8_t>(p, swap_);
      case PlyType::uint8:
        return load_ply_scalar<std::uint8_t>(p, swap_);
      case PlyType::int16:
        return load_ply_scalar<std::int16_t>(p, swap_);
      case PlyType::uint16:
        return load_ply_scalar<std::uint16_t>(p, swap_);
      case PlyType::int32:
        return load_ply_scalar<std::int32_t>(p, swap_);
      case PlyType::uint32:
        return load_ply_scalar<std::uint32_t>(p, swap_);
      case PlyType::float32:
        return load_ply_scalar<float>(p, swap_);
      case PlyType::float64:
        return load_ply_scalar<double>(p, swap_);
    }
    return 0.0;
  }
  std::uint64_t list_length(PlyType count_type, PlyType item) {
    const double n = value(count_type);
    const std::uint64_t left = size_ - at_;
    if (n < 0.0 || n > static_cast<double>(left / ply_type_size(item)))
      fail("a list of " + ply_value_text(n) + " items of " + std::to_string(ply_type_size(item)) +
           " bytes with " + std::to_string(left) + " bytes of the file left");
    return static_cast<std::uint64_t>(n);
  }
  void skip(std::uint64_t n, PlyType item) {
    at_ += n * ply_type_size(item);
  }  // list_length checked
  [[noreturn]] void fail(const std::string& what) const {
    throw MeshImportError(source_ + ": " + element_->name + " " + std::to_string(index_) +
                          " (byte " + std::to_string(value_at_) + "): " + what);
  }
  void finish() const {
    if (at_ != size_)
      throw MeshImportError(source_ + ": " + std::to_string(size_ - at_) +
                            " bytes after the last element (byte " + std::to_string(at_) +
                            "): the header does not describe the body");
  }

 private:
  const unsigned char* data_;
  std::size_t size_, at_;
  std::size_t value_at_ = 0;  // where the value read last starts, for messages
  bool swap_;
  const std::string& source_;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

template <class Values>
float ply_color_component(const Values& values, double v, PlyType t) {
  if (ply_type_is_integer(t)) {
    if (v < 0.0 || v > 255.0)
      values.fail("a colour component of an integer type lies in 0 to 255, found " +
                  ply_value_text(v));
    return static_cast<float>(v) * (1.0f / 255.0f);
  }
  if (!(v >= 0.0 && v <= 1.0))
    values.fail("a colour component of a float type lies in 0 to 1, found " + ply_value_text(v));
  return static_cast<float>(v);
}

template <class Values>
void read_ply_corners(Values& values, const PlyProperty& p, const PlyHeader& h, PolygonSoup& soup) {
  const std::uint64_t n = values.list_length(p.count_type, p.type);
  if (n < 3) values.fail("a face needs at least 3 vertices, this one has " + std::to_string(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    const double i = values.value(p.type);
    if (i < 0.0 || i >= static_cast<double>(h.vertices))
      values.fail("vertex " + ply_value_text(i) + " does not exist (the file has " +
                  std::to_string(h.vertices) + ")");
    soup.face_vertices.push_back(static_cast<std::uint32_t>(i));
  }
  if (soup.face_vertices.size() >= std::numeric_limits<std::uint32_t>::max())
    values.fail("more face corners than 32-bit offsets can count");
  soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
}

template <class Values>
void read_ply_body(Values& values, const PlyHeader& h, PolygonSoup& soup) {
  for (const PlyElement& e : h.elements) {
    if (e.properties.empty()) continue;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      values.at(e, i);
      glm::vec3 position(0.0f);
      glm::vec4 color(1.0f);
      for (const PlyProperty& p : e.properties) {
        if (p.role == PlyRole::corners) {
          read_ply_corners(values, p, h, soup);
          continue;
        }
        if (p.list) {
          values.skip(values.list_length(p.count_type, p.type), p.type);
          continue;
        }
        const double v = values.value(p.type);
        // x, y, z and red, green, blue, alpha are consecutive roles
        const int role = static_cast<int>(p.role);
        if (p.role >= PlyRole::x && p.role <= PlyRole::z) {
          if (!(std::abs(v) <= std::numeric_limits<float>::max()))  // NaN too
            values.fail("x, y and z must be finite floats, found " + ply_value_text(v));
          position[role - static_cast<int>(PlyRole::x)] = static_cast<float>(v);
        } else if (p.role >= PlyRole::red && p.role <= PlyRole::alpha) {
          color[role - static_cast<int>(PlyRole::red)] = ply_color_component(values, v, p.type);
        }
      }
      if (e.kind == PlyKind::vertex) {
        soup.positions.push_back(position);
        if (h.vertex_colors) soup.vertex_colors.push_back(color);
      } else if (e.kind == PlyKind::face && h.face_colors)
        soup.face_colors.push_back(color);
    }
  }
  values.finish();
}

}  // namespace

PolygonSoup read_ply_soup(std::string_view bytes, const std::string& source) {
  PolygonSoup soup;
  soup.source = source;
  MeshTextLines lines(bytes, source, /*hash_comments=*/false);
  PlyHeader h = read_ply_header(lines);
  assign_ply_roles(source, h);
  const std::size_t body = lines.next_offset();
  check_ply_counts(source, h, bytes.size() - body);
  if (h.faces == 0) throw MeshImportError(source + ": the file has no face");
  soup.positions.reserve(h.vertices);
  soup.face_offsets.reserve(h.faces + 1);
  // quads at most without a second allocation, and never more indices than the body has bytes
  soup.face_vertices.reserve(std::min<std::uint64_t>(4 * h.faces, bytes.size() - body));
  if (h.face_colors) soup.face_colors.reserve(h.faces);
  if (h.vertex_colors) soup.vertex_colors.reserve(h.vertices);
  if (h.format == PlyFormat::ascii) {
    PlyAsciiValues values(lines);
    read_ply_body(values, h, soup);
  } else {
    PlyBinaryValues values(bytes, body, h.format, source);
    read_ply_body(values, h, soup);
  }
  return soup;
}

PolygonSoup read_ply_file(const std::filesystem::path& file) {
  const MeshFileBytes bytes(file);
  return read_ply_soup(bytes.view(), file.string());
}

}  // namespace morphomap::geometry_detail
