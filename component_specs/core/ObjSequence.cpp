#include "ObjSequence.generated.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/vtk_series.hpp"
#include "morphomap/io/number_text.hpp"
#include "morphomap/topology/topology_stamp.hpp"

namespace morphomap_pack_core {

class ObjSequence final : public ObjSequenceBase {
 public:
  // The buffers and the extraction are rewritten or rebuilt as needed: a fresh instance writes the
  // same files. The state is the VTK series' frames written so far (its .pvd).
  void save_state(StateWriter& archive) const override { series_.save(archive); }
  void load_state(StateReader& archive) override { series_.load(archive); }

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  void write_series(const Params& param);

  std::string text_;                  // the frame's file, formatted before one write; reused
  std::vector<std::uint32_t> index_;  // vertex cell -> its 1-based line in the file
  // with vtk_series: the surface the series holds, kept as core.VtkSeries keeps it
  std::optional<MeshExtraction> extraction_;
  TopologyStamp built_from_;
  morphomap::VtkSeriesWriter series_;
};

void ObjSequence::write_series(const Params& param) {
  if (!extraction_) {
    MeshExportOptions options;
    options.up_axis = param.up_axis == UpAxis::y ? morphomap::UpAxis::y : morphomap::UpAxis::z;
    extraction_.emplace(options);
    series_.configure(param.prefix, morphomap::VtkEncoding::zlib);
  }
  try {
    const bool rebuilt = follow_map(*extraction_, built_from_, gmap());
    series_.write_frame(context().output_dir(), *extraction_, gmap(), rebuilt, nullptr,
                        frame().current, static_cast<double>(frame().current) / frame().rate,
                        context().file_sink());
  } catch (const MeshExportError& e) {
    throw ComponentError(e.what());
  }
}

void ObjSequence::execute(const Params& param, const Inlets& /*in*/, Outlets& /*out*/) {
  const morphomap::UpAxis up =
      param.up_axis == UpAxis::y ? morphomap::UpAxis::y : morphomap::UpAxis::z;
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld.obj", frame().current);
  const auto path = context().output_dir() / (param.prefix + number);
  // vertices numbered in cell order: the file lists live vertex cells only
  const auto& p = position.column().values();
  index_.assign(gmap().cell_id_capacity(kVertex), 0);
  text_.clear();
  std::uint32_t next = 0;
  foreach_cell(gmap(), kVertex, [&](Dart v) {
    const std::uint32_t c = position.slot(v);
    index_[c] = ++next;
    const glm::vec3 q = exported_direction(p[c], up);
    text_ += "v ";
    append_number(text_, q.x);
    text_ += ' ';
    append_number(text_, q.y);
    text_ += ' ';
    append_number(text_, q.z);
    text_ += '\n';
  });
  foreach_cell(gmap(), kFace, [&](Dart f) {
    text_ += 'f';
    Dart d = f;
    do {
      text_ += ' ';
      append_number(text_, index_[position.slot(d)]);
      d = gmap().alpha(1, gmap().alpha(0, d));
    } while (d != f);
    text_ += '\n';
  });
  context().write_file(path, text_);  // now, or on the run's background writer
  if (param.vtk_series) write_series(param);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::ObjSequence)
