#include "render/material_colors.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec4.hpp>

namespace morphomap::render {
namespace {

/// The Kd of every material of an .mtl that has one, by name.
std::unordered_map<std::string, glm::vec4> read_diffuse_colors(const std::filesystem::path& file) {
  std::unordered_map<std::string, glm::vec4> kd;
  std::ifstream in(file);
  std::string line, name;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "newmtl") {
      std::getline(words >> std::ws, name);
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
    } else if (keyword == "Kd" && !name.empty()) {
      glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
      if (words >> c.r >> c.g >> c.b) kd[name] = c;
    }
  }
  return kd;
}

}  // namespace

void apply_material_colors(PolygonSoup& soup, const std::filesystem::path& library) {
  if (!soup.face_colors.empty() || soup.face_materials.size() != soup.face_count()) return;
  const auto kd = read_diffuse_colors(library);
  if (kd.empty()) return;
  constexpr glm::vec4 kGrey(0.7f, 0.7f, 0.7f, 1.0f);
  std::vector<std::optional<glm::vec4>> of_material;
  bool any = false;
  for (const auto& name : soup.material_names) {
    const auto it = kd.find(name);
    of_material.push_back(it == kd.end() ? std::nullopt : std::optional(it->second));
    any = any || it != kd.end();
  }
  if (!any) return;
  soup.face_colors.resize(soup.face_count(), kGrey);
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t m = soup.face_materials[f];
    if (m < of_material.size() && of_material[m]) soup.face_colors[f] = *of_material[m];
  }
}

}  // namespace morphomap::render
