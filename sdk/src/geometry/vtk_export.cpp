#include "morphomap/geometry/vtk_export.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <zlib.h>
#include <pugixml.hpp>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap {
namespace {

// Numbers separated by spaces, shortest round-trip form (std::to_chars).
template <class T>
std::string number_list(std::span<const T> values) {
  std::string text;
  text.reserve(values.size() * 8);
  char buffer[48];
  for (const T v : values) {
    text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
    text.push_back(' ');
  }
  return text;
}

pugi::xml_node vtk_file(pugi::xml_document& doc, const char* type) {
  auto root = doc.append_child("VTKFile");
  root.append_attribute("type") = type;
  root.append_attribute("version") = "0.1";
  root.append_attribute("byte_order") = "LittleEndian";
  return root;
}

std::string text_of(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw);
  out << '\n';
  return out.str();
}

/// Writes data arrays as ASCII text in the element, or as zlib-compressed blocks appended after
/// the XML (VTK's "appended" format, raw encoding, UInt64 headers).
class ArrayEncoder {
 public:
  explicit ArrayEncoder(VtkEncoding encoding) : encoding_(encoding) {}

  /// Values of type T written as the VTK type `type` (Stored, its C++ type).
  template <class Stored, class T>
  void add(pugi::xml_node parent, const char* type, const std::string& name, unsigned components,
           std::span<const T> values) {
    auto array = parent.append_child("DataArray");
    array.append_attribute("type") = type;
    if (!name.empty()) array.append_attribute("Name") = name.c_str();
    if (components != 1) array.append_attribute("NumberOfComponents") = components;
    if (encoding_ == VtkEncoding::ascii) {
      array.append_attribute("format") = "ascii";
      array.text().set(number_list(values).c_str());
      return;
    }
    array.append_attribute("format") = "appended";
    array.append_attribute("offset") = static_cast<unsigned long long>(appended_.size());
    stored_.resize(values.size() * sizeof(Stored));
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto v = static_cast<Stored>(values[i]);
      std::memcpy(stored_.data() + i * sizeof(Stored), &v, sizeof(Stored));
    }
    append_compressed(stored_);
  }
  /// The root's attributes the encoding needs.
  void describe(pugi::xml_node root) const {
    if (encoding_ == VtkEncoding::ascii) return;
    root.append_attribute("header_type") = "UInt64";
    root.append_attribute("compressor") = "vtkZLibDataCompressor";
  }
  /// The document's text, with the appended data before its closing tag.
  std::string finish(const pugi::xml_document& doc) const {
    std::string text = text_of(doc);
    if (encoding_ == VtkEncoding::ascii) return text;
    const std::string closing = "</VTKFile>\n";
    text.resize(text.size() - closing.size());
    text += "<AppendedData encoding=\"raw\">_";
    text += appended_;
    text += "</AppendedData>";
    text += closing;
    return text;
  }

 private:
  static constexpr std::size_t kBlock = 1u << 15;  // VTK's default block size

  // header: block count, block size, the last block's size (0: a full block), then each block's
  // compressed size; then the blocks. Blocks are compressed on TBB's threads, joined in order.
  void append_compressed(const std::vector<char>& bytes) {
    const std::size_t blocks = (bytes.size() + kBlock - 1) / kBlock;
    compressed_.resize(blocks);
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
      const std::size_t size = std::min(kBlock, bytes.size() - b * kBlock);
      uLongf length = compressBound(static_cast<uLong>(size));
      compressed_[b].resize(length);
      if (compress2(reinterpret_cast<Bytef*>(compressed_[b].data()), &length,
                    reinterpret_cast<const Bytef*>(bytes.data() + b * kBlock),
                    static_cast<uLong>(size), Z_BEST_SPEED) != Z_OK)
        throw std::runtime_error("zlib could not compress a VTK data block");
      compressed_[b].resize(length);
    });
    std::vector<std::uint64_t> header{blocks, kBlock, bytes.size() % kBlock};
    for (const auto& c : compressed_) header.push_back(c.size());
    appended_.append(reinterpret_cast<const char*>(header.data()), header.size() * 8);
    for (const auto& c : compressed_) appended_ += c;
  }

  VtkEncoding encoding_;
  std::string appended_;
  std::vector<char> stored_;
  std::vector<std::string> compressed_;
};

void add_arrays(ArrayEncoder& encoder, pugi::xml_node parent,
                const std::vector<VtkDataArray>& arrays, std::size_t count, const char* what) {
  for (const auto& a : arrays) {
    const std::size_t size = std::visit([](auto values) { return values.size(); }, a.values);
    if (size != count * a.components)
      throw std::invalid_argument("VTK " + std::string(what) + " array '" + a.name + "' has " +
                                  std::to_string(size) + " values for " + std::to_string(count) +
                                  " x " + std::to_string(a.components));
    if (const auto* ints = std::get_if<std::span<const std::int64_t>>(&a.values))
      encoder.add<std::int64_t>(parent, "Int64", a.name, a.components, *ints);
    else
      encoder.add<float>(parent, "Float32", a.name, a.components,
                         std::get<std::span<const float>>(a.values));
  }
}

}  // namespace

std::string vtu_text(const VtkSurface& surface, VtkEncoding encoding) {
  const std::size_t points = surface.points.size() / 3;
  if (surface.points.size() % 3 != 0)
    throw std::invalid_argument("VTK points: " + std::to_string(surface.points.size()) +
                                " values is not a multiple of 3");
  if (surface.face_offsets.empty() || surface.face_offsets.front() != 0 ||
      surface.face_offsets.back() != surface.corners.size())
    throw std::invalid_argument("VTK faces: the offsets must run from 0 to the corner count");
  const std::size_t faces = surface.face_offsets.size() - 1;
  const std::span<const std::uint32_t> ends = surface.face_offsets.subspan(1);
  std::vector<std::uint8_t> types(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    const auto valence = surface.face_offsets[f + 1] - surface.face_offsets[f];
    types[f] = valence == 3 ? 5 : valence == 4 ? 9 : 7;  // triangle, quad, polygon
  }

  ArrayEncoder encoder(encoding);
  pugi::xml_document doc;
  auto root = vtk_file(doc, "UnstructuredGrid");
  encoder.describe(root);
  auto piece = root.append_child("UnstructuredGrid").append_child("Piece");
  piece.append_attribute("NumberOfPoints") = static_cast<unsigned long long>(points);
  piece.append_attribute("NumberOfCells") = static_cast<unsigned long long>(faces);
  add_arrays(encoder, piece.append_child("PointData"), surface.point_data, points, "point");
  add_arrays(encoder, piece.append_child("CellData"), surface.cell_data, faces, "cell");
  encoder.add<float>(piece.append_child("Points"), "Float32", "", 3, surface.points);
  auto cells = piece.append_child("Cells");
  encoder.add<std::int64_t>(cells, "Int64", "connectivity", 1, surface.corners);
  encoder.add<std::int64_t>(cells, "Int64", "offsets", 1, ends);
  encoder.add<std::uint8_t>(cells, "UInt8", "types", 1, std::span<const std::uint8_t>(types));
  return encoder.finish(doc);
}

void write_vtu(const std::filesystem::path& file, const VtkSurface& surface, VtkEncoding encoding) {
  write_atomically(file, vtu_text(surface, encoding));
}

std::string pvd_text(std::span<const VtkSeriesEntry> entries) {
  pugi::xml_document doc;
  auto collection = vtk_file(doc, "Collection").append_child("Collection");
  for (const auto& e : entries) {
    auto dataset = collection.append_child("DataSet");
    dataset.append_attribute("timestep") = e.time;
    dataset.append_attribute("group") = "";
    dataset.append_attribute("part") = "0";
    dataset.append_attribute("file") = e.file.c_str();
  }
  return text_of(doc);
}

void write_pvd(const std::filesystem::path& file, std::span<const VtkSeriesEntry> entries) {
  write_atomically(file, pvd_text(entries));
}

}  // namespace morphomap
