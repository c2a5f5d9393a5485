#pragma once
// Internal: Geomview OFF (ASCII) into a polygon soup: positions in file order, faces as the file
// lists them, face colours when some face has one. MeshImportError names the source and the line.

#include <filesystem>
#include <string>
#include <string_view>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::geometry_detail {

PolygonSoup read_off_soup(std::string_view text, const std::string& source);
PolygonSoup read_off_file(const std::filesystem::path& file);

}  // namespace morphomap::geometry_detail
