#include "morphomap/geometry/ply_writer.hpp"

#include <algorithm>
#include <cstring>

#include "column_lookup.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/io/number_text.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

namespace {

constexpr std::uint32_t kNone = ~std::uint32_t{0};

template <class T>
void put(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

std::uint8_t channel(float c) {
  return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f);
}

}  // namespace

// One file vertex per distinct (mesh vertex, uv, normal) of the corners; without per-corner
// values, the mesh's vertices as they are.
void PlyWriter::split_vertices(const MeshExtraction& extraction) {
  const std::size_t corners = extraction.corner_count();
  written_of_corner_.resize(corners);
  vertex_of_corner_.resize(corners);
  first_variant_.assign(extraction.shared_vertex_count(), kNone);
  next_variant_.clear();
  corner_of_written_.clear();
  const auto same = [&](std::uint32_t a, std::uint32_t b) {
    if (!uvs_ && !normals_) return true;  // no per-corner values: corner_darts_ is not filled
    const Dart x = corner_darts_[a], y = corner_darts_[b];
    return (!uvs_ || (*uvs_)[x] == (*uvs_)[y]) && (!normals_ || (*normals_)[x] == (*normals_)[y]);
  };
  for (std::size_t f = 0, c = 0; c < corners; ++f)
    for (const std::uint32_t v : extraction.face_corners(f)) {
      std::uint32_t w = first_variant_[v];
      while (w != kNone && !same(corner_of_written_[w], static_cast<std::uint32_t>(c)))
        w = next_variant_[w];
      if (w == kNone) {
        w = static_cast<std::uint32_t>(corner_of_written_.size());
        corner_of_written_.push_back(static_cast<std::uint32_t>(c));
        next_variant_.push_back(first_variant_[v]);
        first_variant_[v] = w;
      }
      vertex_of_corner_[c] = v;
      written_of_corner_[c++] = w;
    }
}

// The map's per-corner and per-vertex values the file can carry.
void PlyWriter::find_values(const MeshExtraction& extraction, const GMap* map) {
  uvs_ = nullptr;
  normals_ = nullptr;
  vertex_colors_ = nullptr;
  vertex_alpha_ = false;
  if (!map) return;
  if (const auto* c = geometry_detail::find_typed_column<glm::vec2>(*map, kDartLevel, kUvAttribute))
    uvs_ = &c->values();
  if (const auto* c =
          geometry_detail::find_typed_column<glm::vec3>(*map, kDartLevel, kNormalAttribute))
    normals_ = &c->values();
  if (uvs_ || normals_) extraction.corner_darts(*map, corner_darts_);
  if (const auto* c =
          geometry_detail::find_typed_column<glm::vec4>(*map, kVertex, kVertexColorAttribute))
    vertex_colors_ = &c->values();
  const auto cells = extraction.shared_vertex_cells();
  vertex_alpha_ = vertex_colors_ && std::any_of(cells.begin(), cells.end(), [&](std::uint32_t c) {
                    return (*vertex_colors_)[c].a != 1.0f;
                  });
}

void PlyWriter::header(const MeshExtraction& extraction, bool face_colors, bool face_alpha,
                       bool wide) {
  bytes_ = "ply\nformat binary_little_endian 1.0\ncomment MorphoMap\nelement vertex ";
  append_number(bytes_, corner_of_written_.size());
  bytes_ += "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals_) bytes_ += "property float nx\nproperty float ny\nproperty float nz\n";
  if (uvs_) bytes_ += "property float s\nproperty float t\n";
  if (vertex_colors_) bytes_ += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (vertex_alpha_) bytes_ += "property uchar alpha\n";
  bytes_ += "element face ";
  append_number(bytes_, extraction.face_count());
  bytes_ += wide ? "\nproperty list int int vertex_indices\n"
                 : "\nproperty list uchar int vertex_indices\n";
  if (face_colors) bytes_ += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (face_alpha) bytes_ += "property uchar alpha\n";
  bytes_ += "end_header\n";
}

void PlyWriter::vertices(const MeshExtraction& extraction) {
  const UpAxis up = extraction.options().up_axis;
  const auto cells = extraction.shared_vertex_cells();
  const auto positions = extraction.shared_positions();
  for (const std::uint32_t c : corner_of_written_) {
    const glm::vec3& p = positions[vertex_of_corner_[c]];
    for (int k = 0; k < 3; ++k) put(bytes_, p[k]);
    if (normals_) {
      const glm::vec3 n = exported_direction((*normals_)[corner_darts_[c]], up);
      for (int k = 0; k < 3; ++k) put(bytes_, n[k]);
    }
    if (uvs_) {
      put(bytes_, (*uvs_)[corner_darts_[c]].x);
      put(bytes_, (*uvs_)[corner_darts_[c]].y);
    }
    if (vertex_colors_) {
      const glm::vec4& color = (*vertex_colors_)[cells[vertex_of_corner_[c]]];
      for (int k = 0; k < (vertex_alpha_ ? 4 : 3); ++k) put(bytes_, channel(color[k]));
    }
  }
}

const std::string& PlyWriter::bytes(const MeshExtraction& extraction, const GMap* map) {
  find_values(extraction, map);
  split_vertices(extraction);
  const bool colors = extraction.has_colors();
  const bool alpha = colors && extraction.colors_have_alpha();
  std::size_t valence = 0;
  for (std::size_t f = 0; f < extraction.face_count(); ++f)
    valence = std::max(valence, extraction.first_corner(f + 1) - extraction.first_corner(f));
  const bool wide = valence > 255;  // a polygon of more corners than a uchar counts
  header(extraction, colors, alpha, wide);
  vertices(extraction);
  for (std::size_t f = 0; f < extraction.face_count(); ++f) {
    const std::size_t first = extraction.first_corner(f), end = extraction.first_corner(f + 1);
    if (wide)
      put(bytes_, static_cast<std::int32_t>(end - first));
    else
      put(bytes_, static_cast<std::uint8_t>(end - first));
    for (std::size_t c = first; c < end; ++c)
      put(bytes_, static_cast<std::int32_t>(written_of_corner_[c]));
    if (colors) {
      const glm::vec4 color = extraction.face_color(f);
      for (int k = 0; k < (alpha ? 4 : 3); ++k) put(bytes_, channel(color[k]));
    }
  }
  return bytes_;
}

void write_ply_file(const MeshExtraction& extraction, const GMap* map,
                    const std::filesystem::path& file, PlyWriter& writer, const FileSink& sink) {
  try {
    write_to(sink, file, std::string_view(writer.bytes(extraction, map)));
  } catch (const std::exception& e) {
    throw MeshExportError(file.string() + ": " + e.what());
  }
}

}  // namespace morphomap
