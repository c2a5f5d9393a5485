#include "MeshSequence.generated.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/obj_text.hpp"
#include "morphomap/geometry/ply_writer.hpp"
#include "morphomap/geometry/vtk_series.hpp"
#include "morphomap/io/write_atomically.hpp"
#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap_pack_core {

class MeshSequence final : public MeshSequenceBase {
 public:
  // The extraction is a cache keyed by the map it was built from: a fresh instance rebuilds it and
  // writes the same file. The state is the VTK series' frames written so far (its .pvd).
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::optional<MeshExtraction> extraction_;  // made by the first run, with the run's options
  TopologyStamp built_from_;                  // the topology the extraction holds
  ObjText obj_text_;                          // OBJ formatting buffers, kept between frames
  morphomap::PlyWriter ply_writer_;           // PLY buffers, likewise
  morphomap::VtkSeriesWriter series_;         // with vtk_series
};

void MeshSequence::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  static const char* const kExtensions[] = {"obj", "ply", "off", "stl"};  // Format's order
  const std::string ext = kExtensions[static_cast<int>(param.format)];
  if (!extraction_) {
    MeshExportOptions options;
    options.all_faces = param.all_faces;
    options.up_axis = param.up_axis == UpAxis::y ? morphomap::UpAxis::y : morphomap::UpAxis::z;
    extraction_.emplace(options);
    series_.configure(param.prefix, morphomap::VtkEncoding::zlib);
  }
  MeshExtraction& extraction = *extraction_;
  try {
    const bool rebuilt = follow_map(extraction, built_from_, gmap());
    char number[32];
    std::snprintf(number, sizeof number, "_%04lld", frame().current);
    const auto path = context().output_dir() / (param.prefix + number + "." + ext);
    // formatted now, from this frame's map; written on the run's background writer when it has one
    const FileSink sink = context().file_sink();
    if (param.format == Format::obj) {
      write_obj_file(extraction, &gmap(), path, obj_text_, sink);
    } else if (param.format == Format::ply) {
      write_ply_file(extraction, &gmap(), path, ply_writer_, sink);
    } else {
      write_atomically_via(
          path, [&](const std::filesystem::path& tmp) { write_mesh_file(extraction, tmp); });
    }
    if (param.vtk_series)
      series_.write_frame(context().output_dir(), extraction, gmap(), rebuilt, nullptr,
                          frame().current, static_cast<double>(frame().current) / frame().rate,
                          sink);
  } catch (const MeshExportError& e) {
    throw ComponentError(e.what());
  }
}

void MeshSequence::save_state(StateWriter& archive) const {
  series_.save(archive);
}

void MeshSequence::load_state(StateReader& archive) {
  series_.load(archive);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::MeshSequence)
