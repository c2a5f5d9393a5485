#pragma once
// Small models for the core components' tests: written to a temporary folder with their input
// files, loaded through the real pack registry and run by the engine.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"
#include "morphomap/host/pack_registry.hpp"

namespace morphomap::host::test {

namespace fs = std::filesystem;

inline fs::path temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() /
                   ("morphomap_core_components_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline const PackRegistry& core_packs() {
  static const PackRegistry registry = [] {
    PackRegistry r;
    r.add_directory(MORPHOMAP_TEST_PACK_DIR);
    return r;
  }();
  return registry;
}

/// An input of the model: its file name in the model's folder and the file's text.
struct InputFile {
  std::string name;
  std::string text;
};
using InputFiles = std::map<std::string, InputFile>;

/// Writes model.json (and the input files) into a fresh folder and loads it.
inline Model write_and_load(const fs::path& dir, const std::string& model_json,
                            const InputFiles& inputs = {}) {
  for (const auto& [key, file] : inputs) std::ofstream(dir / file.name) << file.text;
  const auto file = dir / "model.json";
  std::ofstream(file) << model_json;
  return load_model(file, core_packs());
}

/// The "inputs" member of a model for `inputs`.
inline std::string inputs_json(const InputFiles& inputs) {
  std::string text = "{";
  for (const auto& [key, file] : inputs)
    text += (text.size() > 1 ? ", \"" : "\"") + key + "\": \"" + file.name + "\"";
  return text + "}";
}

/// The map one builder instance makes: a model with only that builder in initial_geometry.
struct BuiltMap {
  std::unique_ptr<Model> model;
  std::unique_ptr<Engine> engine;
  const GMap& map() const { return *engine->state().gmap; }
};

/// A model loaded (with `motion` in place of a motion input, when given) and an engine on it, not
/// started: the test steps it.
inline BuiltMap load_run(const std::string& name, const std::string& model_json,
                         const InputFiles& inputs = {},
                         std::shared_ptr<const MotionSource> motion = nullptr) {
  const auto dir = temp_dir(name);
  BuiltMap built;
  built.model = std::make_unique<Model>(write_and_load(dir, model_json, inputs));
  if (motion) built.model->motion = std::move(motion);
  RunOptions options(dir / "out");
  options.check = true;  // the engine validates the map after every topological modifier
  built.engine = std::make_unique<Engine>(*built.model, options);
  return built;
}

inline BuiltMap build_map(const std::string& name, const std::string& instance_json,
                          const InputFiles& inputs = {}) {
  const std::string model_json = R"({ "morphomap": 1, "packs": ["core"], "inputs": )" +
                                 inputs_json(inputs) + R"(, "components": { "build": )" +
                                 instance_json +
                                 R"( }, "lines": { "initial_geometry": ["build"] } })";
  const auto dir = temp_dir(name);
  BuiltMap built;
  built.model = std::make_unique<Model>(write_and_load(dir, model_json, inputs));
  built.engine = std::make_unique<Engine>(*built.model, RunOptions(dir / "out"));
  built.engine->initialise();
  return built;
}

/// Runs `model` to its end with RunOptions::check, exporting into `out`: the map is validated
/// after every frame (a broken one fails the test, naming the frame and the rule, and ends the run)
/// and the engine handed to `each_frame`.
inline void run_validating_each_frame(const Model& model, const fs::path& out,
                                      const std::string& name,
                                      const std::function<void(Engine&, long long)>& each_frame) {
  RunOptions options(out);
  options.check = true;
  Engine engine(model, options);
  engine.initialise();
  while (engine.step()) {
    const long long frame = engine.records().back().frame;
    const auto validity = engine.state().gmap->validate();
    ASSERT_TRUE(validity.ok) << name << " frame " << frame << ": " << validity.rule << ": "
                             << validity.message;
    each_frame(engine, frame);
  }
}

}  // namespace morphomap::host::test
