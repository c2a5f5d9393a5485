#pragma once
// OBJ files keep face colours in their material library: each face's `usemtl` names a material of
// the .mtl beside it, whose `Kd` is the colour (MorphoMap's OBJ writer colours faces this way, one
// material per colour). The renderer reads them so that --color-by face|cluster work on OBJ
// frames as they do on PLY and OFF.

#include <filesystem>

#include "morphomap/geometry/polygon_soup.hpp"

namespace morphomap::render {

/// Fills soup.face_colors from the Kd of each face's material in `library` (the .mtl file), when
/// the soup has no face colours, has face materials and the library gives a Kd to at least one of
/// them; faces of a material without Kd (or of none) get a neutral grey. An unreadable library
/// leaves the soup as it is: the colours are a view, not the mesh.
void apply_material_colors(PolygonSoup& soup, const std::filesystem::path& library);

}  // namespace morphomap::render
