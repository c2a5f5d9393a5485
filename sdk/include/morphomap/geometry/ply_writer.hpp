#pragma once
// An extracted mesh as binary little-endian PLY, with what PLY can hold per vertex: the darts'
// texture coordinates (s, t) and normals (nx, ny, nz), the vertices' colours (red, green, blue
// and alpha when some is not opaque), and per face its colour (with its alpha when the colours
// have one).
//
// PLY has no per-corner values: a mesh vertex whose corners carry different texture coordinates
// or normals (a UV seam, a tear's lips) is written once per distinct pair, as Blender's own PLY
// exporter does, so the file keeps every corner's value and faces stay joined where they agree.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morphomap/geometry/mesh_export.hpp"

namespace morphomap {

class PlyWriter {
 public:
  /// The file's bytes for `extraction`, with `map`'s per-corner "uv" and "normal" and its
  /// vertices' "vertex_color" when it has them (map: the map the extraction was built or refreshed
  /// from, or nullptr). Valid until the next call.
  const std::string& bytes(const MeshExtraction& extraction, const GMap* map);

 private:
  void find_values(const MeshExtraction& extraction, const GMap* map);
  void split_vertices(const MeshExtraction& extraction);
  void header(const MeshExtraction& extraction, bool face_colors, bool face_alpha, bool wide);
  void vertices(const MeshExtraction& extraction);

  const std::vector<glm::vec2>* uvs_ = nullptr;
  const std::vector<glm::vec3>* normals_ = nullptr;
  const std::vector<glm::vec4>* vertex_colors_ = nullptr;  // per vertex cell
  bool vertex_alpha_ = false;
  std::vector<Dart> corner_darts_;
  std::vector<std::uint32_t> written_of_corner_;  // per corner: its vertex in the file
  std::vector<std::uint32_t> vertex_of_corner_;   // per corner: its mesh vertex
  std::vector<std::uint32_t> first_variant_;      // per mesh vertex: its first file vertex
  std::vector<std::uint32_t> next_variant_;       // per file vertex: the next of its mesh vertex
  std::vector<std::uint32_t> corner_of_written_;  // per file vertex: a corner that made it
  std::string bytes_;
};

/// Writes `extraction` as .ply to `file` atomically; MeshExportError names the file.
void write_ply_file(const MeshExtraction& extraction, const GMap* map,
                    const std::filesystem::path& file, PlyWriter& writer);

}  // namespace morphomap
