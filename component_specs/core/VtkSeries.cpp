// @helpers
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "morphomap/topology/traversal.hpp"

namespace {

void append_number(std::string& out, auto value) {
  char text[48];
  out.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// One value of a data array: the number and a separator.
void append_value(std::string& out, auto value) {
  append_number(out, value);
  out.push_back(' ');
}

void append_escaped(std::string& out, const std::string& text) {
  for (const char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out.push_back(c);
    }
}


}  // namespace

// @members
std::shared_ptr<void> extraction_;  // a morphomap::MeshExtraction (declared in the snippet only)
morphomap::TopologyEvents seen_{};
std::size_t seen_darts_ = 0;
const morphomap::GMap* seen_map_ = nullptr;
std::vector<std::int64_t> component_of_dart_;  // per dart: its connected component, by topology
std::vector<std::pair<long long, double>> written_;  // (frame, time) of every file of this run
std::string text_;                                   // the file being written, reused

// @process
const TopologyEvents& events = gmap.events();
const bool same_topology = extraction_ && seen_map_ == &gmap && seen_darts_ == gmap.capacity() &&
                           events.sews == seen_.sews && events.unsews == seen_.unsews &&
                           events.removed_darts == seen_.removed_darts;
if (!extraction_) {
  MeshExportOptions options;
  options.all_faces = param.all_faces;
  options.colors = false;
  extraction_ = std::make_shared<MeshExtraction>(options);
}
auto& extraction = *static_cast<MeshExtraction*>(extraction_.get());
try {
  if (same_topology) {
    extraction.refresh_positions(gmap);
  } else {
    extraction.rebuild(gmap);
    component_of_dart_.assign(gmap.capacity(), -1);
    std::int64_t component = 0;
    foreach_cell(gmap, gmap.dimension() + 1, [&](Dart d) {
      foreach_dart_of_cell(gmap, gmap.dimension() + 1, d,
                           [&](Dart x) { component_of_dart_[x] = component; });
      ++component;
    });
    seen_ = events;
    seen_darts_ = gmap.capacity();
    seen_map_ = &gmap;
  }
} catch (const MeshExportError& e) {
  throw ComponentError(e.what());
}
const SurfaceMesh& mesh = extraction.mesh();
const auto face_darts = extraction.face_darts();
const auto vertex_cells = extraction.vertex_cells();
const unsigned cluster_dim = clusters.cell_dimension();
const bool clustered = !clusters.empty() && gmap.has_cell_ids(cluster_dim);
const bool has_rest = gmap.has_attribute(kVertex, "rest_position");

text_.clear();
text_ +=
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "<UnstructuredGrid>\n<Piece NumberOfPoints=\"";
append_number(text_, mesh.n_vertices());
text_ += "\" NumberOfCells=\"";
append_number(text_, mesh.n_faces());
text_ +=
    "\">\n<PointData>\n"
    "<DataArray type=\"Int64\" Name=\"vertex_cell\" format=\"ascii\">\n";
for (const std::uint32_t c : vertex_cells) append_value(text_, c);
text_ += "\n</DataArray>\n";
if (has_rest) {
  auto rest = gmap.attribute<glm::vec3>(kVertex, "rest_position");
  const auto& rest_of = rest.column().values();
  text_ +=
      "<DataArray type=\"Float32\" Name=\"displacement\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n";
  for (std::size_t v = 0; v < vertex_cells.size(); ++v) {
    const auto p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
    const glm::vec3& r = rest_of[vertex_cells[v]];
    for (int axis = 0; axis < 3; ++axis) append_value(text_, p[axis] - r[axis]);
  }
  text_ += "\n</DataArray>\n";
}
text_ +=
    "</PointData>\n<CellData>\n"
    "<DataArray type=\"Int64\" Name=\"cluster\" format=\"ascii\">\n";
// the face's cluster: the first cluster of the cell (of the clusters' dimension) it bounds
for (const Dart d : face_darts) {
  std::int64_t cluster = -1;
  if (clustered) {
    const auto of = clusters.clusters_of_cell(gmap.cell_id(cluster_dim, d));
    if (!of.empty()) cluster = of.front();
  }
  append_value(text_, cluster);
}
text_ += "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"component\" format=\"ascii\">\n";
for (const Dart d : face_darts) append_value(text_, component_of_dart_[d]);
text_ +=
    "\n</DataArray>\n</CellData>\n<Points>\n"
    "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n";
for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
  const auto p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
  for (int axis = 0; axis < 3; ++axis) append_value(text_, p[axis]);
}
text_ +=
    "\n</DataArray>\n</Points>\n<Cells>\n"
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
for (const auto f : mesh.faces())
  for (const auto v : mesh.fv_range(f)) append_value(text_, v.idx());
text_ += "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
std::size_t corners = 0;
for (const auto f : mesh.faces()) {
  corners += f.valence();
  append_value(text_, corners);
}
// VTK cell types: 5 triangle, 9 quad, 7 any other polygon
text_ += "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
for (const auto f : mesh.faces()) {
  const auto valence = f.valence();
  append_value(text_, valence == 3 ? 5 : valence == 4 ? 9 : 7);
}
text_ += "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";

char number[32];
std::snprintf(number, sizeof number, "_%04lld", frame.current);
const std::string file_name = param.prefix + number + ".vtu";
write_atomically(context.output_dir() / file_name, text_);

// the collection names every frame written so far, so a run stopped later still loads
written_.emplace_back(frame.current, static_cast<double>(frame.current) / frame.rate);
text_.clear();
text_ +=
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
for (const auto& [f, time] : written_) {
  std::snprintf(number, sizeof number, "_%04lld", f);
  text_ += "<DataSet timestep=\"";
  append_number(text_, time);
  text_ += "\" group=\"\" part=\"0\" file=\"";
  append_escaped(text_, param.prefix + number + ".vtu");
  text_ += "\"/>\n";
}
text_ += "</Collection>\n</VTKFile>\n";
write_atomically(context.output_dir() / (param.prefix + ".pvd"), text_);

// @save
// The extraction is a cache rebuilt on a miss; the frames written so far make the .pvd.
archive.write(static_cast<std::uint64_t>(written_.size()));
for (const auto& [f, t] : written_) {
  archive.write(static_cast<std::int64_t>(f));
  archive.write(t);
}

// @load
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
