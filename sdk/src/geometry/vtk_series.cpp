#include "morphomap/geometry/vtk_series.hpp"

#include <cstdio>

#include <glm/vec4.hpp>

#include "column_lookup.hpp"
#include "morphomap/clusters/clusters.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace {

std::string frame_name(const std::string& prefix, long long frame) {
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld", frame);
  return prefix + number + ".vtu";
}

}  // namespace

void VtkSeriesWriter::number_components(const GMap& map) {
  component_of_dart_.assign(map.capacity(), -1);
  std::int64_t component = 0;
  foreach_cell(map, map.dimension() + 1, [&](Dart d) {
    foreach_dart_of_cell(map, map.dimension() + 1, d,
                         [&](Dart x) { component_of_dart_[x] = component; });
    ++component;
  });
}

void VtkSeriesWriter::write_frame(const std::filesystem::path& dir,
                                  const MeshExtraction& extraction, const GMap& map, bool rebuilt,
                                  const Clusters* clusters, long long frame, double time,
                                  const FileSink& sink) {
  if (rebuilt || component_of_dart_.size() != map.capacity()) number_components(map);
  const auto face_darts = extraction.face_darts();
  // the shared vertices only, as the OBJ writer: OpenMesh's copies are no points of the map's
  const auto vertex_cells = extraction.shared_vertex_cells();
  const auto positions = extraction.shared_positions();

  points_.resize(vertex_cells.size() * 3);
  for (std::size_t v = 0; v < vertex_cells.size(); ++v) {
    const glm::vec3& p = positions[v];
    for (int axis = 0; axis < 3; ++axis) points_[3 * v + static_cast<std::size_t>(axis)] = p[axis];
  }
  offsets_.assign(1, 0);
  corners_.clear();
  for (std::size_t f = 0; f < face_darts.size(); ++f) {
    const auto corners = extraction.face_corners(f);
    corners_.insert(corners_.end(), corners.begin(), corners.end());
    offsets_.push_back(static_cast<std::uint32_t>(corners_.size()));
  }
  VtkSurface surface{points_, offsets_, corners_, {}, {}};
  vertex_cell_.assign(vertex_cells.begin(), vertex_cells.end());
  surface.point_data.push_back({"vertex_cell", 1, std::span<const std::int64_t>(vertex_cell_)});
  if (const auto* rest =
          geometry_detail::find_typed_column<glm::vec3>(map, kVertex, "rest_position")) {
    displacement_.resize(points_.size());
    for (std::size_t v = 0; v < vertex_cells.size(); ++v) {
      const glm::vec3 at_rest =
          exported_direction(rest->values()[vertex_cells[v]], extraction.options().up_axis);
      for (std::size_t axis = 0; axis < 3; ++axis)
        displacement_[3 * v + axis] = points_[3 * v + axis] - at_rest[static_cast<int>(axis)];
    }
    surface.point_data.push_back({"displacement", 3, std::span<const float>(displacement_)});
  }
  if (const auto* colors =
          geometry_detail::find_typed_column<glm::vec4>(map, kVertex, kVertexColorAttribute)) {
    vertex_color_.resize(4 * vertex_cells.size());
    for (std::size_t v = 0; v < vertex_cells.size(); ++v)
      for (int k = 0; k < 4; ++k)
        vertex_color_[4 * v + static_cast<std::size_t>(k)] = colors->values()[vertex_cells[v]][k];
    surface.point_data.push_back({"vertex_color", 4, std::span<const float>(vertex_color_)});
  }

  const bool clustered =
      clusters && !clusters->empty() && map.has_cell_ids(clusters->cell_dimension());
  const auto* material =
      geometry_detail::find_typed_column<std::uint32_t>(map, kDartLevel, kMaterialAttribute);
  cluster_.assign(face_darts.size(), -1);
  component_.resize(face_darts.size());
  material_.resize(material ? face_darts.size() : 0);
  for (std::size_t f = 0; f < face_darts.size(); ++f) {
    if (clustered) {
      const auto of =
          clusters->clusters_of_cell(map.cell_id(clusters->cell_dimension(), face_darts[f]));
      if (!of.empty()) cluster_[f] = of.front();
    }
    component_[f] = component_of_dart_[face_darts[f]];
    if (material) material_[f] = material->values()[face_darts[f]];
  }
  if (clusters)
    surface.cell_data.push_back({"cluster", 1, std::span<const std::int64_t>(cluster_)});
  surface.cell_data.push_back({"component", 1, std::span<const std::int64_t>(component_)});
  if (material)
    surface.cell_data.push_back({"material", 1, std::span<const std::int64_t>(material_)});
  write_to(sink, dir / frame_name(prefix_, frame), vtu_text(surface, encoding_));

  // the collection names every frame written so far, so a run stopped later still loads
  if (!written_.empty() && written_.back().first == frame) written_.pop_back();
  written_.emplace_back(frame, time);
  std::vector<VtkSeriesEntry> entries;
  entries.reserve(written_.size());
  for (const auto& [f, t] : written_) entries.push_back({t, frame_name(prefix_, f)});
  write_to(sink, dir / (prefix_ + ".pvd"), pvd_text(entries));
}

}  // namespace morphomap
