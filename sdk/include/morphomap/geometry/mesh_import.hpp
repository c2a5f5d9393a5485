#pragma once
// Surface meshes into 2-maps: from a file (MorphoMap's OBJ, OFF and PLY readers, OpenMesh's STL
// reader), or from an OpenMesh mesh in memory. Both go through a PolygonSoup, so both follow the
// rules of make_surface_from_polygons (manifold edges and vertices, any orientation).

#include <filesystem>
#include <string>

#include <OpenMesh/Core/Utils/color_cast.hh>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/surface_mesh.hpp"

namespace morphomap {

/// Positions, faces (vertex indices in file order) and face colours of a mesh file (.obj, .off,
/// .ply, .stl). OBJ, OFF and PLY are read by MorphoMap's own readers, which check every count and
/// index against the file and name the line (or byte) of what they refuse (docs/meshes.md); STL
/// by OpenMesh's. The faces are taken exactly as the file lists them: OpenMesh's own importer
/// would silently split non-manifold faces off and refuse inconsistently oriented ones, which a
/// G-map can represent. STL has no vertex indices; OpenMesh's STL reader joins corners with equal
/// coordinates. Throws MeshImportError naming the file when it cannot be opened or parsed.
PolygonSoup read_polygon_soup(const std::filesystem::path& file);

/// The same soup as OpenMesh's reader for the file's extension gives it: the path STL takes, and
/// for OBJ, OFF and PLY an independent reader that tests compare MorphoMap's readers with.
/// OpenMesh's OFF and PLY readers trust the counts a file states (a hostile file makes them ask
/// for gigabytes or loop for minutes): read_polygon_soup is the one for files from elsewhere.
PolygonSoup read_polygon_soup_with_openmesh(const std::filesystem::path& file);

/// read_polygon_soup + make_surface_from_polygons; errors name the file.
GMap import_surface_mesh(const std::filesystem::path& file, const SurfaceBuildOptions& options = {},
                         SurfaceBuildReport* report = nullptr);

/// The soup of an OpenMesh polygon or triangle mesh (any traits): one soup vertex per mesh vertex
/// (by index), the mesh's faces, and its face colours when the mesh has them.
template <class Mesh>
PolygonSoup polygon_soup_from_openmesh(const Mesh& mesh, std::string source = "<OpenMesh mesh>") {
  PolygonSoup soup;
  soup.source = std::move(source);
  soup.positions.resize(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    soup.positions[static_cast<std::size_t>(v.idx())] =
        glm::vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
  soup.face_vertices.reserve(mesh.n_halfedges() / 2);
  for (const auto f : mesh.faces()) {
    for (const auto v : mesh.fv_range(f))
      soup.face_vertices.push_back(static_cast<std::uint32_t>(v.idx()));
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.face_vertices.size()));
    if (mesh.has_face_colors()) {
      const auto c = OpenMesh::color_cast<OpenMesh::Vec4f>(mesh.color(f));
      soup.face_colors.emplace_back(c[0], c[1], c[2], c[3]);
    }
  }
  return soup;
}

/// A 2-map of an OpenMesh mesh in memory.
template <class Mesh>
GMap make_surface_from_openmesh(const Mesh& mesh, const SurfaceBuildOptions& options = {},
                                SurfaceBuildReport* report = nullptr) {
  return make_surface_from_polygons(polygon_soup_from_openmesh(mesh), options, report);
}

}  // namespace morphomap
