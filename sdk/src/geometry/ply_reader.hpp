#pragma once
// Internal: PLY (ASCII, binary little and big endian) into a polygon soup: the vertex element's x,
// y, z and red, green, blue (alpha), the face element's vertex index lists in file order and its
// red, green, blue (alpha) colours; every other property and element skipped by its type. MeshImportError names the source
// and the header line, the body line (ASCII) or the byte (binary).

#include <filesystem>
#include <string>
#include <string_view>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::geometry_detail {

PolygonSoup read_ply_soup(std::string_view bytes, const std::string& source);
PolygonSoup read_ply_file(const std::filesystem::path& file);

}  // namespace morphomap::geometry_detail
