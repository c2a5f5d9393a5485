// @helpers
#include <cstdio>
#include <filesystem>
#include <memory>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/io/write_atomically.hpp"

// @members
std::shared_ptr<void>
    extraction_;  // a morphomap::MeshExtraction (declared in the snippet's file only)
morphomap::TopologyEvents seen_{};
std::size_t seen_darts_ = 0;
const morphomap::GMap* seen_map_ = nullptr;

// @process
const std::string& ext = param.format;
if (ext != "obj" && ext != "ply" && ext != "off" && ext != "stl")
  throw ComponentError("format '" + ext + "': expected obj, ply, off or stl");
const TopologyEvents& events = gmap.events();
const bool same_topology = extraction_ && seen_map_ == &gmap && seen_darts_ == gmap.capacity() &&
                           events.sews == seen_.sews && events.unsews == seen_.unsews &&
                           events.removed_darts == seen_.removed_darts;
if (!extraction_) {
  MeshExportOptions options;
  options.all_faces = param.all_faces;
  extraction_ = std::make_shared<MeshExtraction>(options);
}
auto& extraction = *static_cast<MeshExtraction*>(extraction_.get());
try {
  if (same_topology) {
    extraction.refresh_positions(gmap);
  } else {
    extraction.rebuild(gmap);
    seen_ = events;
    seen_darts_ = gmap.capacity();
    seen_map_ = &gmap;
  }
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld", frame.current);
  const auto path = context.output_dir() / (param.prefix + number + "." + ext);
  write_atomically_via(path, [&](const std::filesystem::path& tmp) { write_mesh_file(extraction, tmp); });
} catch (const MeshExportError& e) {
  throw ComponentError(e.what());
}

// @stateless
// The extraction is a cache keyed by the map it was built from: a fresh instance rebuilds it and
// writes the same file.
