#include "mesh_text.hpp"

#include <fstream>

namespace morphomap::geometry_detail {

MeshFileBytes::MeshFileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw MeshImportError(file.string() + ": cannot be opened");
  size_ = static_cast<std::size_t>(in.tellg());
  data_ = std::make_unique_for_overwrite<char[]>(size_);
  in.seekg(0);
  if (!in.read(data_.get(), static_cast<std::streamsize>(size_)))
    throw MeshImportError(file.string() + ": cannot be read");
}

}  // namespace morphomap::geometry_detail
