#pragma once
// An extracted mesh as Wavefront OBJ text (and its .mtl when the faces have materials or colours),
// formatted
// with std::to_chars into buffers kept from frame to frame and written with one write.
//
// OpenMesh's writer prints each value through a stream with nine fixed decimals: a 512 x 512
// frame took 330-515 ms, ten times the frame's own work (issue 22). Here every float is its
// shortest text that reads back to the same float, the vertices and faces are formatted in
// chunks on TBB's threads and joined in order, so the bytes do not depend on the thread count.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "morphomap/geometry/material_library.hpp"
#include "morphomap/geometry/mesh_export.hpp"

namespace morphomap {

class ObjText {
 public:
  /// The OBJ text of `extraction`: a comment with the counts, `mtllib material_library` and
  /// `usemtl` lines when the map's darts name materials (GMap::material_names) or the faces have
  /// colours, a named material winning over a colour (`material_library` is the .mtl file's name,
  /// written beside the OBJ), a `v` line per mesh vertex and an `f` line per face (1-based
  /// indices). With `map` (the map the extraction was built or refreshed from), its darts' "uv"
  /// (vec2) and "normal" (vec3) become a `vt` / `vn` line per face corner and `f v/t/n` corners,
  /// and its vertices' "vertex_color" (vec4) `v x y z r g b` (OBJ has no vertex alpha).
  /// Valid until the next call.
  std::string_view obj(const MeshExtraction& extraction, const GMap* map,
                       std::string_view material_library);
  /// The .mtl text for the last obj() call: the map's material library with an entry for each name
  /// it lacks (MaterialLibrary), then one material per distinct colour of the faces without a
  /// named material, named as its `usemtl` lines name it (Kd the colour, d its alpha).
  std::string_view mtl() const { return mtl_; }

 private:
  struct CornerValues {
    const std::vector<glm::vec2>* uvs = nullptr;
    const std::vector<glm::vec3>* normals = nullptr;
  };
  CornerValues corner_values(const MeshExtraction& extraction, const GMap* map);
  bool name_materials(const MeshExtraction& extraction, const GMap* map, bool colors);
  void name_colors(const MeshExtraction& extraction);

  std::vector<std::string> chunks_;              // per chunk of vertices or faces, reused
  std::vector<std::uint32_t> material_of_face_;  // per face: an index into labels_
  std::vector<std::string> labels_;              // the usemtl names
  MaterialLibrary library_;
  std::vector<Dart> corner_darts_;  // per face corner, its dart (for the per-corner values)
  std::string text_, mtl_;
};

/// Writes `extraction` (and `map`'s per-corner values, as obj() does) to `file` (.obj) atomically
/// with ObjText, the .mtl beside it (same stem) when the faces have materials or colours.
/// MeshExportError names the file when it cannot be written.
void write_obj_file(const MeshExtraction& extraction, const GMap* map,
                    const std::filesystem::path& file, ObjText& text);

}  // namespace morphomap
