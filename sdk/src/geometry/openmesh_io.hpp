#pragma once
// Internal: the small pieces of OpenMesh's IO machinery the importer and the exporter share.

#include <filesystem>
#include <string>

namespace morphomap::geometry_detail {

/// The file's extension in lower case, with its dot (".obj").
std::string lower_extension(const std::filesystem::path& file);
/// Whether OpenMesh registered a reader / writer for the file's extension. (IOManager::can_read
/// cannot tell: the OFF and PLY readers decide by opening a file named "dummy.<ext>".)
bool openmesh_reads(const std::filesystem::path& file);
bool openmesh_writes(const std::filesystem::path& file);

/// Silences OpenMesh's log and error streams for a scope: the callers report failures themselves
/// (a refused face during extraction, a failed read) and OpenMesh's lines would only be noise.
class QuietOpenMesh {
 public:
  QuietOpenMesh();
  ~QuietOpenMesh();
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool err_enabled_;
  bool log_enabled_;
};

}  // namespace morphomap::geometry_detail
