#pragma once
// VTK XML files for ParaView: a polygon surface as one UnstructuredGrid piece (.vtu, ASCII or
// zlib-compressed binary) and a
// time series as a collection (.pvd). Written through pugixml (names and file names escaped by
// it) and write_atomically, so a run stopped part way leaves a series that loads.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace morphomap {

/// One named data array: `components` values per point (or per cell), flat.
struct VtkDataArray {
  std::string name;
  unsigned components = 1;
  std::variant<std::span<const std::int64_t>, std::span<const float>> values;
};

/// A surface of polygons: point i at points[3i .. 3i+3), face f's corners (point indices) at
/// corners[face_offsets[f] .. face_offsets[f+1]).
struct VtkSurface {
  std::span<const float> points;
  std::span<const std::uint32_t> face_offsets;  // face count + 1 entries, starting at 0
  std::span<const std::uint32_t> corners;
  std::vector<VtkDataArray> point_data;
  std::vector<VtkDataArray> cell_data;
};

/// How a .vtu holds its arrays: ASCII text in each element, or binary blocks appended after the
/// XML and compressed with zlib (VTK's vtkZLibDataCompressor, UInt64 headers), which ParaView
/// reads several times faster and which is a fraction of the size.
enum class VtkEncoding : std::uint8_t { ascii, zlib };

/// The .vtu text of the surface (triangles as VTK type 5, quads 9, other polygons 7). Throws
/// std::invalid_argument when an array's size does not match the points or faces it belongs to.
std::string vtu_text(const VtkSurface& surface, VtkEncoding encoding = VtkEncoding::ascii);
void write_vtu(const std::filesystem::path& file, const VtkSurface& surface,
               VtkEncoding encoding = VtkEncoding::ascii);

struct VtkSeriesEntry {
  double time = 0.0;
  std::string file;  // relative to the collection's folder
};
/// The collection of every entry, in order.
std::string pvd_text(std::span<const VtkSeriesEntry> entries);
void write_pvd(const std::filesystem::path& file, std::span<const VtkSeriesEntry> entries);

}  // namespace morphomap
