#include "morphomap/geometry/mesh_import.hpp"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include "face_darts.hpp"
#include "obj_reader.hpp"
#include "off_reader.hpp"
#include "openmesh_io.hpp"
#include "ply_reader.hpp"

namespace morphomap {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Attributes::StatusInfo;

// Receives what an OpenMesh reader parses and keeps it as a polygon soup, untouched: no
// connectivity is built here, so the file's faces reach make_surface_from_polygons as written.
// Everything a surface does not need (normals, texture coordinates, status) is ignored; face and
// vertex colours are kept.
class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  explicit SoupImporter(PolygonSoup& soup) : soup_(soup) {}

  bool halfedge_input() const { return halfedge_input_; }
  bool face_colors_seen() const { return face_colors_seen_; }
  bool vertex_colors_seen() const { return vertex_colors_seen_; }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    soup_.positions.emplace_back(p[0], p[1], p[2]);
    return VertexHandle(static_cast<int>(soup_.positions.size() - 1));
  }
  VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3f(0.0f, 0.0f, 0.0f)); }
  void set_point(VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (v.is_valid() && static_cast<std::size_t>(v.idx()) < soup_.positions.size())
      soup_.positions[static_cast<std::size_t>(v.idx())] = glm::vec3(p[0], p[1], p[2]);
  }

  FaceHandle add_face(const VHandles& vertices) override {
    for (const auto v : vertices)
      // an invalid handle (-1) becomes an index the builder reports as out of range
      soup_.face_vertices.push_back(v.is_valid() ? static_cast<std::uint32_t>(v.idx())
                                                 : geometry_detail::kUnassigned);
    soup_.face_offsets.push_back(static_cast<std::uint32_t>(soup_.face_vertices.size()));
    return FaceHandle(static_cast<int>(soup_.face_count() - 1));
  }

  void set_color(FaceHandle f, const OpenMesh::Vec3uc& c) override {
    store_color(f, OpenMesh::color_cast<OpenMesh::Vec4f>(c));
  }
  void set_color(FaceHandle f, const OpenMesh::Vec4uc& c) override {
    store_color(f, OpenMesh::color_cast<OpenMesh::Vec4f>(c));
  }
  void set_color(FaceHandle f, const OpenMesh::Vec3f& c) override {
    store_color(f, OpenMesh::Vec4f(c[0], c[1], c[2], 1.0f));
  }
  void set_color(FaceHandle f, const OpenMesh::Vec4f& c) override { store_color(f, c); }
  void set_color(VertexHandle v, const OpenMesh::Vec3uc& c) override {
    store_color(v, OpenMesh::color_cast<OpenMesh::Vec4f>(c));
  }
  void set_color(VertexHandle v, const OpenMesh::Vec4uc& c) override {
    store_color(v, OpenMesh::color_cast<OpenMesh::Vec4f>(c));
  }
  void set_color(VertexHandle v, const OpenMesh::Vec3f& c) override {
    store_color(v, OpenMesh::Vec4f(c[0], c[1], c[2], 1.0f));
  }
  void set_color(VertexHandle v, const OpenMesh::Vec4f& c) override { store_color(v, c); }

  // Halfedge-level input (OpenMesh's .om topology chunks) has no face vertex lists to keep.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override {
    halfedge_input_ = true;
    return HalfedgeHandle();
  }
  FaceHandle add_face(HalfedgeHandle) override {
    halfedge_input_ = true;
    return FaceHandle();
  }

  // --- ignored -----------------------------------------------------------------------------
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

  void reserve(unsigned int vertices, unsigned int, unsigned int faces) override {
    soup_.positions.reserve(vertices);
    soup_.face_offsets.reserve(std::size_t{faces} + 1);
  }
  size_t n_vertices() const override { return soup_.positions.size(); }
  size_t n_faces() const override { return soup_.face_count(); }
  size_t n_edges() const override { return 0; }

 private:
  void store_color(FaceHandle f, const OpenMesh::Vec4f& c) {
    if (!f.is_valid() || static_cast<std::size_t>(f.idx()) >= soup_.face_count()) return;
    // faces without a colour of their own stay opaque white
    if (soup_.face_colors.size() < soup_.face_count())
      soup_.face_colors.resize(soup_.face_count(), glm::vec4(1.0f));
    soup_.face_colors[static_cast<std::size_t>(f.idx())] = glm::vec4(c[0], c[1], c[2], c[3]);
    face_colors_seen_ = true;
  }
  void store_color(VertexHandle v, const OpenMesh::Vec4f& c) {
    if (!v.is_valid() || static_cast<std::size_t>(v.idx()) >= soup_.positions.size()) return;
    if (soup_.vertex_colors.size() < soup_.positions.size())
      soup_.vertex_colors.resize(soup_.positions.size(), glm::vec4(1.0f));
    soup_.vertex_colors[static_cast<std::size_t>(v.idx())] = glm::vec4(c[0], c[1], c[2], c[3]);
    vertex_colors_seen_ = true;
  }

  PolygonSoup& soup_;
  bool halfedge_input_ = false;
  bool face_colors_seen_ = false;
  bool vertex_colors_seen_ = false;
};

}  // namespace

namespace {

void require_regular_mesh_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw MeshImportError(file.string() + ": no such file (or not a regular file)");
}

}  // namespace

PolygonSoup read_polygon_soup(const std::filesystem::path& file) {
  require_regular_mesh_file(file);
  const std::string ext = geometry_detail::lower_extension(file);
  if (ext == ".obj") return geometry_detail::read_obj_file(file);
  if (ext == ".off") return geometry_detail::read_off_file(file);
  if (ext == ".ply") return geometry_detail::read_ply_file(file);
  return read_polygon_soup_with_openmesh(file);
}

PolygonSoup read_polygon_soup_with_openmesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  require_regular_mesh_file(file);
  const std::string ext = file.extension().string();
  if (!geometry_detail::openmesh_reads(file))
    throw MeshImportError(name + ": OpenMesh has no reader for the extension '" + ext +
                          "' (use .obj, .off, .ply or .stl)");
  PolygonSoup soup;
  soup.source = name;
  SoupImporter importer(soup);
  OpenMesh::IO::Options options(OpenMesh::IO::Options::FaceColor |
                                OpenMesh::IO::Options::VertexColor);
  bool read = false;
  {
    geometry_detail::QuietOpenMesh quiet;  // the failure is reported below, with the file name
    read = OpenMesh::IO::IOManager().read(name, importer, options);
  }
  if (!read)
    throw MeshImportError(name + ": OpenMesh could not parse the file as " + ext.substr(1));
  if (importer.halfedge_input())
    throw MeshImportError(name +
                          ": the file stores halfedge topology instead of face vertex lists; "
                          "export it as OBJ, OFF, PLY or STL");
  if (soup.face_count() == 0) throw MeshImportError(name + ": the file has no face");
  // Colours that were requested but never delivered leave no trace.
  if (!importer.face_colors_seen()) soup.face_colors.clear();
  soup.face_colors.resize(soup.face_colors.empty() ? 0 : soup.face_count(), glm::vec4(1.0f));
  if (!importer.vertex_colors_seen()) soup.vertex_colors.clear();
  soup.vertex_colors.resize(soup.vertex_colors.empty() ? 0 : soup.positions.size(),
                            glm::vec4(1.0f));
  return soup;
}

GMap import_surface_mesh(const std::filesystem::path& file, const SurfaceBuildOptions& options,
                         SurfaceBuildReport* report) {
  const PolygonSoup soup = read_polygon_soup(file);
  GMap map = make_surface_from_polygons(soup, options, report);
  // an OBJ's mtllib is relative to the OBJ's folder: kept absolute, so exporters find it
  if (!soup.material_library.empty())
    map.set_material_library(std::filesystem::absolute(file.parent_path() / soup.material_library)
                                 .lexically_normal()
                                 .string());
  return map;
}

}  // namespace morphomap
