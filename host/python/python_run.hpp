#pragma once
// What `morphomap.open()` returns, on the C++ side: a loaded model and the engine that runs it,
// stepped by frame, line or component (docs/python.md). Every step counts in serial(), so that a
// Frame can tell whether the engine's memory it views is still its own frame's.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morphomap/geometry/flat_mesh.hpp"
#include "morphomap/geometry/mesh_export.hpp"
#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::python {

struct OpenOptions {
  host::ParamOverrides set;  // "instance.param" -> a JSON value's text
  host::InputOverrides inputs;
  std::vector<std::filesystem::path> plugins;
  std::filesystem::path out;  // empty: morphomap-out/<the model's folder>, as the command line
  std::optional<long long> first, last;
  long long frame_step = 1;
  bool check = false;
};

/// The packs from each plugin directory, MORPHOMAP_PLUGIN_PATH, then those installed beside the
/// module; loaded once per list of directories (a model holds the packs it uses).
const host::PackRegistry& registry_for(const std::vector<std::filesystem::path>& plugins);

/// Polygons over vertex cell ids (the rows of Run::positions_column()): face f has corners
/// indices[offsets[f] .. offsets[f + 1]).
struct Faces {
  std::vector<std::uint32_t> offsets, indices;
};

class Run {
 public:
  /// Loads and checks the model: throws host::ModelError with every problem.
  Run(const std::filesystem::path& model_file, const OpenOptions& options);

  /// One whole frame (the initial lines first); false once the last frame has run.
  bool step_frame();
  bool step_line();
  bool step_component();
  /// Runs until line `line` has ended (false if the run ends first); std::invalid_argument when
  /// the model has no such line with a component in it.
  bool step_to_end_of_line(const std::string& line);
  /// Runs until instance `instance` has run (false if the run ends first).
  bool step_past(const std::string& instance);

  host::Engine& engine() { return *engine_; }
  const host::Model& model() const { return model_; }
  std::uint64_t serial() const { return serial_; }
  /// The frame the last step was in (the model's first frame before any step).
  long long frame() const { return frame_; }

  /// The current map's vertex positions, one per vertex cell id (its "position" column); empty
  /// before the map exists. The memory is the engine's: valid until the next step.
  std::vector<glm::vec3>* positions_column();
  /// The current map's faces, remade when the run stepped since the last call, as FlatMesh
  /// flattens them (as the studio draws them): a 2-map's faces, a 3-map's boundary faces (those
  /// the exporters write). std::invalid_argument when there is no map yet.
  const Faces& faces();

 private:
  bool after(bool ran);
  void flatten(const GMap& map);

  host::Model model_;
  std::unique_ptr<host::Engine> engine_;  // after the model: it refers to it
  std::uint64_t serial_ = 0;
  long long frame_ = 0;
  FlatMesh flat_;
  bool flat_built_ = false;
  Faces faces_;
  std::uint64_t faces_serial_ = ~std::uint64_t{0};
};

}  // namespace morphomap::python
