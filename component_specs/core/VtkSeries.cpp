#include "VtkSeries.generated.hpp"

#include <optional>
#include <utility>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/vtk_series.hpp"
#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap_pack_core {

class VtkSeries final : public VtkSeriesBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  std::optional<MeshExtraction> extraction_;  // made by the first run, with the run's options
  TopologyStamp built_from_;                  // the topology the extraction holds
  morphomap::VtkSeriesWriter series_;
};

void VtkSeries::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  if (!extraction_) {
    MeshExportOptions options;
    options.all_faces = param.all_faces;
    options.colors = false;
    options.up_axis = param.up_axis == UpAxis::y ? morphomap::UpAxis::y : morphomap::UpAxis::z;
    extraction_.emplace(options);
    series_.configure(param.prefix, param.encoding == Encoding::zlib
                                        ? morphomap::VtkEncoding::zlib
                                        : morphomap::VtkEncoding::ascii);
  }
  try {
    const bool rebuilt = follow_map(*extraction_, built_from_, gmap());
    series_.write_frame(context().output_dir(), *extraction_, gmap(), rebuilt, &clusters(),
                        frame().current, static_cast<double>(frame().current) / frame().rate,
                        context().file_sink());
  } catch (const MeshExportError& e) {
    throw ComponentError(e.what());
  }
}

void VtkSeries::save_state(StateWriter& archive) const {
  series_.save(archive);
}

void VtkSeries::load_state(StateReader& archive) {
  series_.load(archive);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::VtkSeries)
