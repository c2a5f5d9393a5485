#pragma once
// A run's surface as a VTK series for ParaView: a .vtu per frame and the .pvd collection that
// lists every frame written so far, shared by core.VtkSeries and the `vtk_series` option of the
// other mesh exporters. Every file is rewritten under a temporary name and renamed, so a run that
// fails part way leaves a series that loads.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/geometry/vtk_export.hpp"

namespace morphomap {

class Clusters;

class VtkSeriesWriter {
 public:
  /// The file names' prefix and the encoding; before the first write_frame.
  void configure(std::string prefix, VtkEncoding encoding) {
    prefix_ = std::move(prefix);
    encoding_ = encoding;
  }

  /// Writes DIR/PREFIX_FRAME.vtu (frame on 4 digits) from `extraction`, made or refreshed from
  /// `map` (`rebuilt`: its topology changed since the last call), and DIR/PREFIX.pvd. Cell data:
  /// "cluster" (the first cluster of the cell the face bounds, -1 for none; with `clusters`),
  /// "component" (the connected component, numbered by smallest dart), "material" (the darts'
  /// material value, 0 for none; with the map's "material" attribute). Point data: "vertex_cell",
  /// "displacement" (position minus "rest_position") when the map keeps rest positions, and
  /// "vertex_color" (RGBA) when its vertices have colours.
  void write_frame(const std::filesystem::path& dir, const MeshExtraction& extraction,
                   const GMap& map, bool rebuilt, const Clusters* clusters, long long frame,
                   double time);

  /// (frame, time) of every file written: what a checkpoint keeps to rewrite the .pvd on resume.
  const std::vector<std::pair<long long, double>>& written() const { return written_; }
  /// The frames written, through a component's state archive (StateWriter / StateReader).
  template <class Archive>
  void save(Archive& archive) const {
    archive.write(static_cast<std::uint64_t>(written_.size()));
    for (const auto& [f, t] : written_) {
      archive.write(static_cast<std::int64_t>(f));
      archive.write(t);
    }
  }
  template <class Archive>
  void load(Archive& archive) {
    std::uint64_t count = 0;
    archive.read(count);
    written_.clear();
    for (std::uint64_t i = 0; i < count; ++i) {
      std::int64_t f = 0;
      double t = 0.0;
      archive.read(f);
      archive.read(t);
      written_.emplace_back(static_cast<long long>(f), t);
    }
  }

 private:
  void number_components(const GMap& map);

  std::string prefix_ = "frame";
  VtkEncoding encoding_ = VtkEncoding::zlib;
  std::vector<std::int64_t> component_of_dart_;  // per dart: its connected component
  std::vector<std::pair<long long, double>> written_;
  // the arrays of the file being written, reused from frame to frame
  std::vector<float> points_, displacement_, vertex_color_;
  std::vector<std::uint32_t> offsets_, corners_;
  std::vector<std::int64_t> vertex_cell_, cluster_, component_, material_;
};

}  // namespace morphomap
