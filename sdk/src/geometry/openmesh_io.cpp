#include "openmesh_io.hpp"

#include <algorithm>
#include <cctype>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace morphomap::geometry_detail {

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace {

// The filter strings list every registered extension as "*.ext " (e.g. "All files ( *.obj *.off
// )").
bool listed(const std::string& filters, const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  return ext.size() >= 2 && filters.find("*" + ext + " ") != std::string::npos;
}

}  // namespace

bool openmesh_reads(const std::filesystem::path& file) {
  return listed(OpenMesh::IO::IOManager().qt_read_filters(), file);
}

bool openmesh_writes(const std::filesystem::path& file) {
  return listed(OpenMesh::IO::IOManager().qt_write_filters(), file);
}

QuietOpenMesh::QuietOpenMesh()
    : err_enabled_(omerr().is_enabled()), log_enabled_(omlog().is_enabled()) {
  omerr().disable();
  omlog().disable();
}

QuietOpenMesh::~QuietOpenMesh() {
  if (err_enabled_) omerr().enable();
  if (log_enabled_) omlog().enable();
}

}  // namespace morphomap::geometry_detail
