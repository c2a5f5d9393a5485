#include "ply_lists.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::geometry_detail {

namespace {

struct Property {
  unsigned size = 0;        // bytes of a scalar, or of a list's items
  unsigned count_size = 0;  // a list: bytes of its length; 0 for a scalar
  bool count_signed = false;
};
struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};
enum class Encoding { ascii, little, big };
struct Layout {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  // byte after end_header's line
};

std::optional<unsigned> type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return std::nullopt;
}

/// One header line into the layout; false when it cannot be followed.
bool read_header_line(const std::string& line, Layout& layout) {
  std::istringstream words(line);
  std::string word;
  words >> word;
  if (word == "format") {
    std::string f;
    words >> f;
    layout.encoding = f == "binary_little_endian" ? Encoding::little
                      : f == "binary_big_endian"  ? Encoding::big
                                                  : Encoding::ascii;
  } else if (word == "element") {
    Element e;
    if (!(words >> e.name >> e.count)) return false;
    layout.elements.push_back(std::move(e));
  } else if (word == "property") {
    if (layout.elements.empty()) return false;
    std::string type, count_type, item_type;
    words >> type;
    Property p;
    if (type == "list") {
      words >> count_type >> item_type;
      const auto c = type_size(count_type), i = type_size(item_type);
      if (!c || !i) return false;
      p = {*i, *c, count_type[0] != 'u'};
    } else {
      const auto sz = type_size(type);
      if (!sz) return false;
      p.size = *sz;
    }
    layout.elements.back().properties.push_back(p);
  }
  return true;
}

std::optional<Layout> read_layout(const std::string& bytes) {
  Layout layout;
  std::size_t at = 0;
  while (at < bytes.size()) {
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) return std::nullopt;
    std::string line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    if (line == "end_header") {
      layout.body = at;
      return layout;
    }
    if (!read_header_line(line, layout)) return std::nullopt;
  }
  return std::nullopt;
}

[[noreturn]] void refuse(const std::filesystem::path& file, const Element& e, std::uint64_t index,
                         std::uint64_t length, std::uint64_t left) {
  throw MeshImportError(file.string() + ": " + e.name + " " + std::to_string(index) +
                        " claims a list of " + std::to_string(length) + " items with " +
                        std::to_string(left) + " bytes of the file left: a broken or hostile file");
}

std::uint64_t read_length(const std::string& bytes, std::size_t at, const Property& p,
                          Encoding encoding) {
  std::uint64_t raw = 0;
  unsigned char b[4] = {};
  std::memcpy(b, bytes.data() + at, p.count_size);
  for (unsigned k = 0; k < p.count_size; ++k) {
    const unsigned byte = encoding == Encoding::little ? p.count_size - 1 - k : k;
    raw = (raw << 8) | b[byte];
  }
  const std::uint64_t sign = std::uint64_t{1} << (8 * p.count_size - 1);
  if (p.count_signed && (raw & sign)) return ~std::uint64_t{0};  // negative: no file holds it
  return raw;
}

void walk_binary(const std::filesystem::path& file, const std::string& bytes, const Layout& l) {
  std::size_t at = l.body;
  for (const auto& e : l.elements)
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) {
        if (p.count_size == 0) {
          at += p.size;
          if (at > bytes.size()) return;  // truncated: OpenMesh refuses it
          continue;
        }
        if (at + p.count_size > bytes.size()) return;
        const std::uint64_t length = read_length(bytes, at, p, l.encoding);
        at += p.count_size;
        const std::uint64_t left = bytes.size() - at;
        if (length > left / p.size) refuse(file, e, i, length, left);
        at += static_cast<std::size_t>(length) * p.size;
      }
}

void walk_ascii(const std::filesystem::path& file, const std::string& bytes, const Layout& l) {
  std::istringstream in(bytes.substr(l.body));
  std::string token;
  for (const auto& e : l.elements)
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) {
        if (!(in >> token)) return;  // the body ends early: OpenMesh refuses it
        if (p.count_size == 0) continue;
        std::uint64_t length = 0;
        if (token.empty() || token.size() > 18 ||
            token.find_first_not_of("0123456789") != std::string::npos)
          return;  // not a length OpenMesh can read either
        length = std::stoull(token);
        const auto pos = in.tellg();
        const std::uint64_t left =
            pos < 0 ? 0 : bytes.size() - l.body - static_cast<std::uint64_t>(pos);
        if (length > left) refuse(file, e, i, length, left);
        for (std::uint64_t k = 0; k < length && in >> token; ++k) {
        }
      }
}

}  // namespace

void check_ply_lists(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream whole;
  whole << in.rdbuf();
  const std::string bytes = whole.str();
  const auto layout = read_layout(bytes);
  if (!layout) return;
  if (layout->encoding == Encoding::ascii)
    walk_ascii(file, bytes, *layout);
  else
    walk_binary(file, bytes, *layout);
}

}  // namespace morphomap::geometry_detail
