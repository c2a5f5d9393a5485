#include "morphomap/geometry/obj_text.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "column_lookup.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/io/number_text.hpp"
#include "morphomap/io/write_atomically.hpp"

namespace morphomap {

namespace {

constexpr std::size_t kObjChunk = 8192;  // vertices or faces formatted by one task
// The usemtl of faces without a material after faces with one (OBJ cannot go back to none).
const std::string kNoMaterialName = "none";

void append_material(std::string& out, const std::string& name) {
  out += "usemtl ";
  out += name;
  out += '\n';
}

using ColorBits = std::array<std::uint32_t, 4>;

struct ColorBitsHash {
  std::size_t operator()(const ColorBits& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint32_t v : c) h = (h ^ v) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

ColorBits bits_of(const glm::vec4& c) {
  return {std::bit_cast<std::uint32_t>(c[0]), std::bit_cast<std::uint32_t>(c[1]),
          std::bit_cast<std::uint32_t>(c[2]), std::bit_cast<std::uint32_t>(c[3])};
}

/// Formats items [0, count) in chunks on TBB's threads, then joins them in order into `out`.
template <class Format>
void format_in_chunks(std::vector<std::string>& chunks, std::size_t count, std::string& out,
                      Format format) {
  const std::size_t n = (count + kObjChunk - 1) / kObjChunk;
  if (chunks.size() < n) chunks.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        chunks[c].clear();
                        format(chunks[c], c * kObjChunk, std::min(count, (c + 1) * kObjChunk));
                      }
                    });
  for (std::size_t c = 0; c < n; ++c) out += chunks[c];
}

}  // namespace

// The darts of every face corner, in the extraction's corner order, when the map has values on
// them: a face's corners are its darts (alpha_1 alpha_0)^k from its face dart.
ObjText::CornerValues ObjText::corner_values(const MeshExtraction& extraction, const GMap* map) {
  CornerValues values;
  if (!map) return values;
  const auto* uvs = geometry_detail::find_typed_column<glm::vec2>(*map, kDartLevel, kUvAttribute);
  const auto* normals =
      geometry_detail::find_typed_column<glm::vec3>(*map, kDartLevel, kNormalAttribute);
  if (!uvs && !normals) return values;
  extraction.corner_darts(*map, corner_darts_);
  values.uvs = uvs ? &uvs->values() : nullptr;
  values.normals = normals ? &normals->values() : nullptr;
  return values;
}

// Faces named by the map's "material" darts: usemtl with the names, the source's library (and an
// entry for each name it lacks) as the .mtl.
bool ObjText::name_materials(const MeshExtraction& extraction, const GMap* map, bool colors) {
  if (!map || map->material_names().empty()) return false;
  const auto* material =
      geometry_detail::find_typed_column<std::uint32_t>(*map, kDartLevel, kMaterialAttribute);
  if (!material) return false;
  const auto names = map->material_names();
  labels_.assign(1, kNoMaterialName);
  labels_.insert(labels_.end(), names.begin(), names.end());
  const auto faces = extraction.face_darts();
  material_of_face_.resize(faces.size());
  bool unnamed = false;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::uint32_t m = material->values()[faces[f]];
    material_of_face_[f] = m < labels_.size() ? m : 0;
    unnamed = unnamed || material_of_face_[f] == 0;
  }
  // faces without a material take their colour's, when the map has colours
  const std::size_t skip = unnamed && !colors ? 0 : 1;
  const std::span<const std::string> listed(labels_.data() + skip, labels_.size() - skip);
  mtl_ = library_.text(map->material_library(), listed);
  return true;
}

// Faces coloured by the map's "color" attribute: one material per distinct colour, for every face
// that has no named material (all of them in a map without materials).
void ObjText::name_colors(const MeshExtraction& extraction) {
  std::unordered_map<ColorBits, std::uint32_t, ColorBitsHash> materials;
  const bool named = !material_of_face_.empty();
  material_of_face_.resize(extraction.face_count(), 0);
  for (std::size_t f = 0; f < extraction.face_count(); ++f) {
    if (named && material_of_face_[f] != 0) continue;
    const glm::vec4 color = extraction.face_color(f);
    const auto [it, added] =
        materials.try_emplace(bits_of(color), static_cast<std::uint32_t>(labels_.size()));
    material_of_face_[f] = it->second;
    if (!added) continue;
    labels_.push_back("color_" + std::to_string(materials.size() - 1));
    mtl_ += "newmtl " + labels_.back() + "\nKd ";
    for (int k = 0; k < 3; ++k) {
      append_number(mtl_, color[k]);
      mtl_ += k < 2 ? ' ' : '\n';
    }
    mtl_ += "d ";
    append_number(mtl_, extraction.colors_have_alpha() ? color[3] : 1.0f);
    mtl_ += '\n';
  }
}

std::string_view ObjText::obj(const MeshExtraction& extraction, const GMap* map,
                              std::string_view material_library) {
  text_.clear();
  mtl_.clear();
  text_ += "# MorphoMap: ";
  append_number(text_, extraction.shared_vertex_count());
  text_ += " vertices, ";
  append_number(text_, extraction.face_count());
  text_ += " faces\n";

  material_of_face_.clear();
  labels_.clear();
  const bool colors = extraction.has_colors();
  const bool named = name_materials(extraction, map, colors);
  if (named || colors) {
    text_ += "mtllib ";
    text_.append(material_library);
    text_ += '\n';
  }
  if (colors) name_colors(extraction);

  const std::vector<glm::vec4>* vertex_colors = nullptr;
  if (map)
    if (const auto* c =
            geometry_detail::find_typed_column<glm::vec4>(*map, kVertex, kVertexColorAttribute))
      vertex_colors = &c->values();
  const auto cells = extraction.shared_vertex_cells();
  const auto positions = extraction.shared_positions();
  format_in_chunks(chunks_, extraction.shared_vertex_count(), text_,
                   [&](std::string& out, std::size_t begin, std::size_t end) {
                     for (std::size_t v = begin; v < end; ++v) {
                       const glm::vec3& p = positions[v];
                       out += "v ";
                       append_number(out, p[0]);
                       out += ' ';
                       append_number(out, p[1]);
                       out += ' ';
                       append_number(out, p[2]);
                       if (vertex_colors) {  // r g b, as OBJ's vertex colour extension has them
                         const glm::vec4& c = (*vertex_colors)[cells[v]];
                         for (int k = 0; k < 3; ++k) {
                           out += ' ';
                           append_number(out, c[k]);
                         }
                       }
                       out += '\n';
                     }
                   });
  const CornerValues corners = corner_values(extraction, map);
  format_in_chunks(chunks_, corners.uvs ? extraction.corner_count() : 0, text_,
                   [&](std::string& out, std::size_t begin, std::size_t end) {
                     for (std::size_t c = begin; c < end; ++c) {
                       const glm::vec2 uv = (*corners.uvs)[corner_darts_[c]];
                       out += "vt ";
                       append_number(out, uv.x);
                       out += ' ';
                       append_number(out, uv.y);
                       out += '\n';
                     }
                   });
  format_in_chunks(chunks_, corners.normals ? extraction.corner_count() : 0, text_,
                   [&](std::string& out, std::size_t begin, std::size_t end) {
                     for (std::size_t c = begin; c < end; ++c) {
                       const glm::vec3 n = exported_direction((*corners.normals)[corner_darts_[c]],
                                                              extraction.options().up_axis);
                       out += "vn ";
                       append_number(out, n.x);
                       out += ' ';
                       append_number(out, n.y);
                       out += ' ';
                       append_number(out, n.z);
                       out += '\n';
                     }
                   });
  format_in_chunks(chunks_, extraction.face_count(), text_,
                   [&](std::string& out, std::size_t begin, std::size_t end) {
                     for (std::size_t f = begin; f < end; ++f) {
                       // a material line where the face's colour differs from the face before it
                       if (!material_of_face_.empty() &&
                           (f == 0 || material_of_face_[f] != material_of_face_[f - 1]))
                         append_material(out, labels_[material_of_face_[f]]);
                       out += 'f';
                       std::size_t corner = extraction.first_corner(f) + 1;
                       for (const std::uint32_t v : extraction.face_corners(f)) {
                         out += ' ';
                         append_number(out, std::size_t{v} + 1);
                         if (corners.uvs || corners.normals) out += '/';
                         if (corners.uvs) append_number(out, corner);
                         if (corners.normals) {
                           out += '/';
                           append_number(out, corner);
                         }
                         ++corner;
                       }
                       out += '\n';
                     }
                   });
  return text_;
}

void write_obj_file(const MeshExtraction& extraction, const GMap* map,
                    const std::filesystem::path& file, ObjText& text, const FileSink& sink) {
  const std::filesystem::path mtl_file = std::filesystem::path(file).replace_extension(".mtl");
  const std::string_view obj = text.obj(extraction, map, mtl_file.filename().string());
  try {
    if (!text.mtl().empty()) write_to(sink, mtl_file, text.mtl());
    write_to(sink, file, obj);
  } catch (const std::exception& e) {
    throw MeshExportError(file.string() + ": " + e.what());
  }
}

}  // namespace morphomap
