#include "render/render_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

#include <glm/common.hpp>

#include "morphomap/geometry/mesh_import.hpp"
#include "render/material_colors.hpp"

namespace morphomap::render {
namespace {

// Union-find over vertex indices, with path halving.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

RenderMesh make_render_mesh(PolygonSoup soup) {
  RenderMesh mesh;
  const auto n_vertices = static_cast<std::uint32_t>(soup.positions.size());
  std::vector<Edge> corners;  // one entry per face side, sorted to count the faces of each edge
  corners.reserve(soup.face_vertices.size());
  std::vector<std::uint32_t> parent(n_vertices);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      if (a >= n_vertices || b >= n_vertices)
        throw MeshImportError(soup.source + ": face " + std::to_string(f) + " uses vertex " +
                              std::to_string(std::max(a, b)) + " of " + std::to_string(n_vertices));
      if (a != b) corners.emplace_back(std::min(a, b), std::max(a, b));
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  }
  std::sort(corners.begin(), corners.end());
  for (std::size_t i = 0; i < corners.size();) {
    std::size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    mesh.edges.push_back(corners[i]);
    if (j - i == 1) mesh.boundary_edges.push_back(corners[i]);
    i = j;
  }
  // Components numbered in the order of their first face, so colours follow the file order.
  std::vector<std::uint32_t> number(n_vertices, UINT32_MAX);
  mesh.face_component.reserve(soup.face_count());
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const auto face = soup.face(f);
    std::uint32_t c = 0;
    if (!face.empty()) {
      auto& slot = number[find_root(parent, face[0])];
      if (slot == UINT32_MAX) slot = mesh.component_count++;
      c = slot;
    }
    mesh.face_component.push_back(c);
  }
  mesh.soup = std::move(soup);
  return mesh;
}

RenderMesh load_render_mesh(const std::filesystem::path& file) {
  PolygonSoup soup = read_polygon_soup(file);
  if (!soup.material_library.empty())
    apply_material_colors(soup, file.parent_path() / soup.material_library);
  return make_render_mesh(std::move(soup));
}

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

void Bounds::add(const Bounds& b) {
  if (b.empty) return;
  add(b.min);
  add(b.max);
}

Bounds mesh_bounds(const PolygonSoup& soup) {
  Bounds b;
  for (const auto v : soup.face_vertices)
    if (v < soup.positions.size()) b.add(soup.positions[v]);
  return b;
}

ColorBy parse_color_by(const std::string& text) {
  if (text == "cluster") return ColorBy::cluster;
  if (text == "component") return ColorBy::component;
  if (text == "face") return ColorBy::face;
  throw std::invalid_argument("--color-by " + text + ": expected cluster, component or face");
}

namespace {

/// Faces of the material "crack" (core.Unsew's exposed_material in the 3D examples: the faces a
/// crack opened) in one colour of their own, whatever the colouring, so the cracks read at once.
void paint_cracks(const PolygonSoup& soup, std::vector<glm::vec3>& colors) {
  if (soup.face_materials.size() != colors.size()) return;
  const auto crack =
      std::find(soup.material_names.begin(), soup.material_names.end(), kCrackMaterial);
  if (crack == soup.material_names.end()) return;
  const auto m = static_cast<std::uint32_t>(crack - soup.material_names.begin());
  for (std::size_t f = 0; f < colors.size(); ++f)
    if (soup.face_materials[f] == m) colors[f] = kCrackColor;
}

}  // namespace

std::vector<glm::vec3> face_colors(const RenderMesh& mesh, ColorBy by, std::string* note) {
  const auto& soup = mesh.soup;
  std::vector<glm::vec3> out(soup.face_count());
  const bool has_colors = soup.face_colors.size() == soup.face_count() && soup.face_count() > 0;
  if (by != ColorBy::component && !has_colors) {
    if (note)
      *note = soup.source + ": no face colours in the file; colouring by connected component";
    by = ColorBy::component;
  }
  switch (by) {
    case ColorBy::component:
      for (std::size_t f = 0; f < out.size(); ++f) out[f] = palette_color(mesh.face_component[f]);
      break;
    case ColorBy::face:
      for (std::size_t f = 0; f < out.size(); ++f) out[f] = glm::vec3(soup.face_colors[f]);
      break;
    case ColorBy::cluster: {
      // Clusters in the order their colour first appears; 8-bit keys, as the files store them.
      std::map<std::uint32_t, std::uint32_t> cluster_of;
      for (std::size_t f = 0; f < out.size(); ++f) {
        const glm::vec4 c = glm::clamp(soup.face_colors[f], 0.0f, 1.0f) * 255.0f + 0.5f;
        const std::uint32_t key = (static_cast<std::uint32_t>(c.r) << 16) |
                                  (static_cast<std::uint32_t>(c.g) << 8) |
                                  static_cast<std::uint32_t>(c.b);
        const auto it =
            cluster_of.emplace(key, static_cast<std::uint32_t>(cluster_of.size())).first;
        out[f] = palette_color(it->second);
      }
      break;
    }
  }
  paint_cracks(soup, out);
  return out;
}

}  // namespace morphomap::render
