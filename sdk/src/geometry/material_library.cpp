#include "morphomap/geometry/material_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "morphomap/geometry/palette.hpp"
#include "morphomap/io/number_text.hpp"

namespace morphomap {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// Statements whose last word is a file: the texture maps of the MTL format.
bool names_a_file(std::string_view keyword) {
  return keyword.starts_with("map_") || keyword == "bump" || keyword == "disp" ||
         keyword == "decal" || keyword == "refl" || keyword == "norm";
}

/// `line` with its last word made absolute against `folder` when it is a relative path.
std::string with_absolute_file(std::string_view line, const std::filesystem::path& folder) {
  const std::size_t space = line.find_last_of(" \t");
  if (space == std::string_view::npos) return std::string(line);
  const std::filesystem::path file(line.substr(space + 1));
  if (file.is_absolute()) return std::string(line);
  return std::string(line.substr(0, space + 1)) + (folder / file).lexically_normal().string();
}

}  // namespace

void MaterialLibrary::load(const std::string& library) {
  loaded_path_ = library;
  loaded_ = true;
  library_text_.clear();
  defined_.clear();
  if (library.empty()) return;
  std::ifstream in(library, std::ios::binary);
  if (!in) return;
  const std::filesystem::path folder = std::filesystem::path(library).parent_path();
  std::string line;
  while (std::getline(in, line)) {
    const std::string_view text = trimmed(line);
    const std::string_view keyword = text.substr(0, text.find_first_of(" \t"));
    if (keyword == "newmtl") defined_.emplace_back(trimmed(text.substr(keyword.size())));
    library_text_ += names_a_file(keyword) ? with_absolute_file(text, folder) : std::string(text);
    library_text_ += '\n';
  }
}

std::string_view MaterialLibrary::text(const std::string& library,
                                       std::span<const std::string> names) {
  if (!loaded_ || library != loaded_path_) load(library);
  text_ = library_text_;
  for (std::size_t m = 0; m < names.size(); ++m) {
    if (std::find(defined_.begin(), defined_.end(), names[m]) != defined_.end()) continue;
    const glm::vec3 color = palette_color(static_cast<std::uint32_t>(m));
    text_ += "newmtl ";
    text_ += names[m];
    text_ += "\nKd ";
    for (int k = 0; k < 3; ++k) {
      append_number(text_, color[k]);
      text_ += k < 2 ? ' ' : '\n';
    }
  }
  return text_;
}

}  // namespace morphomap
