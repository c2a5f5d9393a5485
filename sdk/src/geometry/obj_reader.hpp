#pragma once
// Internal: Wavefront OBJ into a polygon soup (positions in file order, faces, per-corner texture
// coordinates and normals, usemtl materials, vertex colours). MeshImportError names the source and the line.

#include <filesystem>
#include <string>
#include <string_view>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::geometry_detail {

PolygonSoup read_obj_soup(std::string_view text, const std::string& source);
PolygonSoup read_obj_file(const std::filesystem::path& file);

}  // namespace morphomap::geometry_detail
