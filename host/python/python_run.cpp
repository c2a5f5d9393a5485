#include "python_run.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <boost/dll/runtime_symbol_info.hpp>

namespace morphomap::python {

namespace fs = std::filesystem;

namespace {

/// The packs installed beside the module: <libdir>/morphomap/python/morphomap*.so finds
/// <libdir>/morphomap/packs (the build tree mirrors the install tree).
fs::path packs_beside_module() {
  return (boost::dll::this_line_location().parent_path() / ".." / "packs").lexically_normal();
}

host::RunOptions run_options(const host::Model& model, const OpenOptions& o) {
  host::RunOptions options;
  options.output_dir =
      o.out.empty() ? fs::path("morphomap-out") / model.file.parent_path().filename() : o.out;
  options.check = o.check;
  options.first = o.first;
  options.last = o.last;
  options.frame_step = o.frame_step;
  options.param_overrides = o.set;
  options.input_overrides = o.inputs;
  return options;
}

}  // namespace

const host::PackRegistry& registry_for(const std::vector<fs::path>& plugins) {
  // Loaded once per list: loading maps every pack's library, and a model keeps what it uses.
  static std::map<std::vector<fs::path>, std::unique_ptr<host::PackRegistry>> registries;
  auto& slot = registries[plugins];
  if (slot) return *slot;
  std::vector<fs::path> dirs = host::PackRegistry::search_path(plugins);
  // before the python executable's own default, which is the last one
  dirs.insert(dirs.end() - 1, packs_beside_module());
  slot = std::make_unique<host::PackRegistry>();
  std::vector<fs::path> seen;
  for (const auto& dir : dirs) {
    const fs::path d = dir.lexically_normal();
    if (std::find(seen.begin(), seen.end(), d) == seen.end()) seen.push_back(d);
  }
  slot->add_search_path(seen);
  return *slot;
}

Run::Run(const fs::path& model_file, const OpenOptions& options)
    : model_(
          host::load_model(model_file, registry_for(options.plugins), options.set, options.inputs)),
      engine_(std::make_unique<host::Engine>(model_, run_options(model_, options))),
      frame_(options.first.value_or(model_.first_frame)) {}

bool Run::after(bool ran) {
  ++serial_;
  if (engine_->position().initialised) frame_ = engine_->state().frame.current;
  return ran;
}

bool Run::step_frame() {
  return after(engine_->step());
}
bool Run::step_line() {
  return after(engine_->step_line());
}
bool Run::step_component() {
  return after(engine_->step_component());
}

bool Run::step_to_end_of_line(const std::string& line) {
  const auto it = model_.lines.find(line);
  if (it == model_.lines.end() || it->second.empty()) {
    std::string known;
    for (const auto& [name, steps] : model_.lines)
      if (!steps.empty()) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("the model has no line '" + line +
                                "' with a component in it; its lines: " + known);
  }
  for (;;) {
    engine_->begin_frame();  // between frames: the cursor names the frame's first line
    const host::EnginePosition p = engine_->position();
    if (p.done) return after(false);
    if (!step_line()) return false;
    if (p.line == line) return true;
  }
}

bool Run::step_past(const std::string& instance) {
  if (!model_.instances.contains(instance))
    throw std::invalid_argument("the model has no component instance '" + instance + "'");
  for (;;) {
    if (!step_component()) return false;
    if (engine_->last_instance() == instance) return true;
  }
}

std::vector<glm::vec3>* Run::positions_column() {
  auto& gmap = engine_->state().gmap;
  if (!gmap || !gmap->has_attribute(0, "position")) return nullptr;
  return &gmap->attribute<glm::vec3>(0, "position").column().values();
}

void Run::flatten(const GMap& map) {
  if (flat_built_)
    flat_.update(map);
  else
    flat_.rebuild(map);
  flat_built_ = true;
  faces_.offsets.assign(flat_.face_offsets().begin(), flat_.face_offsets().end());
  faces_.indices.assign(flat_.corners().begin(), flat_.corners().end());
}

const Faces& Run::faces() {
  const auto& gmap = engine_->state().gmap;
  if (!gmap) throw std::invalid_argument("no map yet: the initial lines have not built one");
  if (faces_serial_ == serial_) return faces_;
  flatten(*gmap);
  faces_serial_ = serial_;
  return faces_;
}

}  // namespace morphomap::python
