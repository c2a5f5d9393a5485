#include "VtkSeries.generated.hpp"

#include <cstdio>
#include <optional>
#include <utility>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/vtk_export.hpp"
#include "morphomap/topology/topology_stamp.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap_pack_core {

class VtkSeries final : public VtkSeriesBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::optional<MeshExtraction> extraction_;     // made by the first run, with the run's options
  TopologyStamp built_from_;                     // the topology the extraction holds
  std::vector<std::int64_t> component_of_dart_;  // per dart: its connected component, by topology
  std::vector<std::pair<long long, double>> written_;  // (frame, time) of every file of this run
  // the arrays of the file being written, reused from frame to frame
  std::vector<float> points_, displacement_;
  std::vector<std::uint32_t> offsets_, corners_;
  std::vector<std::int64_t> vertex_cell_, cluster_, component_;
};

void VtkSeries::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const bool same_topology = extraction_ && built_from_.matches(gmap());
  if (!extraction_) {
    MeshExportOptions options;
    options.all_faces = param.all_faces;
    options.colors = false;
    extraction_.emplace(options);
  }
  MeshExtraction& extraction = *extraction_;
  try {
    if (same_topology) {
      extraction.refresh_positions(gmap());
    } else {
      extraction.rebuild(gmap());
      component_of_dart_.assign(gmap().capacity(), -1);
      std::int64_t component = 0;
      foreach_cell(gmap(), gmap().dimension() + 1, [&](Dart d) {
        foreach_dart_of_cell(gmap(), gmap().dimension() + 1, d,
                             [&](Dart x) { component_of_dart_[x] = component; });
        ++component;
      });
      built_from_ = TopologyStamp(gmap());
    }
  } catch (const MeshExportError& e) {
    throw ComponentError(e.what());
  }
  const SurfaceMesh& mesh = extraction.mesh();
  const auto face_darts = extraction.face_darts();
  const auto vertex_cells = extraction.vertex_cells();
  const unsigned cluster_dim = clusters().cell_dimension();
  const bool clustered = !clusters().empty() && gmap().has_cell_ids(cluster_dim);
  const bool has_rest = gmap().has_attribute(kVertex, "rest_position");

  points_.assign(mesh.n_vertices() * 3, 0.0f);
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
    const auto p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
    for (int axis = 0; axis < 3; ++axis) points_[3 * v + static_cast<std::size_t>(axis)] = p[axis];
  }
  offsets_.assign(1, 0);
  corners_.clear();
  for (const auto f : mesh.faces()) {
    for (const auto v : mesh.fv_range(f)) corners_.push_back(static_cast<std::uint32_t>(v.idx()));
    offsets_.push_back(static_cast<std::uint32_t>(corners_.size()));
  }
  VtkSurface surface{points_, offsets_, corners_, {}, {}};
  vertex_cell_.assign(vertex_cells.begin(), vertex_cells.end());
  surface.point_data.push_back({"vertex_cell", 1, std::span<const std::int64_t>(vertex_cell_)});
  if (has_rest) {
    const auto& rest_of = gmap().attribute<glm::vec3>(kVertex, "rest_position").column().values();
    displacement_.resize(points_.size());
    for (std::size_t v = 0; v < vertex_cells.size(); ++v)
      for (std::size_t axis = 0; axis < 3; ++axis)
        displacement_[3 * v + axis] =
            points_[3 * v + axis] - rest_of[vertex_cells[v]][static_cast<int>(axis)];
    surface.point_data.push_back({"displacement", 3, std::span<const float>(displacement_)});
  }
  // the face's cluster: the first cluster of the cell (of the clusters' dimension) it bounds
  cluster_.assign(face_darts.size(), -1);
  component_.resize(face_darts.size());
  for (std::size_t f = 0; f < face_darts.size(); ++f) {
    if (clustered) {
      const auto of = clusters().clusters_of_cell(gmap().cell_id(cluster_dim, face_darts[f]));
      if (!of.empty()) cluster_[f] = of.front();
    }
    component_[f] = component_of_dart_[face_darts[f]];
  }
  surface.cell_data.push_back({"cluster", 1, std::span<const std::int64_t>(cluster_)});
  surface.cell_data.push_back({"component", 1, std::span<const std::int64_t>(component_)});

  char number[32];
  std::snprintf(number, sizeof number, "_%04lld", frame().current);
  write_vtu(context().output_dir() / (param.prefix + number + ".vtu"), surface);

  // the collection names every frame written so far, so a run stopped later still loads
  written_.emplace_back(frame().current, static_cast<double>(frame().current) / frame().rate);
  std::vector<VtkSeriesEntry> entries;
  entries.reserve(written_.size());
  for (const auto& [f, time] : written_) {
    std::snprintf(number, sizeof number, "_%04lld", f);
    entries.push_back({time, param.prefix + number + ".vtu"});
  }
  write_pvd(context().output_dir() / (param.prefix + ".pvd"), entries);
}

void VtkSeries::save_state(StateWriter& archive) const {
  // The extraction is a cache rebuilt on a miss; the frames written so far make the .pvd.
  archive.write(static_cast<std::uint64_t>(written_.size()));
  for (const auto& [f, t] : written_) {
    archive.write(static_cast<std::int64_t>(f));
    archive.write(t);
  }
}

void VtkSeries::load_state(StateReader& archive) {
  std::uint64_t count = 0;
  archive.read(count);
  written_.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    std::int64_t f = 0;
    double t = 0.0;
    archive.read(f);
    archive.read(t);
    written_.emplace_back(static_cast<long long>(f), t);
  }
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::VtkSeries)
