#pragma once
// A model file: which packs, which component instances with which parameters, and the process
// lines they run in. Loading checks everything it can before any frame runs and reports every
// problem at once, each with the JSON pointer where it is.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphomap/component/spec.hpp"
#include "morphomap/host/pack_registry.hpp"
#include "morphomap/motion/afs.hpp"

namespace morphomap::host {

inline constexpr int kModelSchemaVersion = 1;

/// The paper's seven lines: the first two run once, the others once per frame, in this order.
inline const std::vector<std::string> kInitialLines = {"initial_geometry", "initial_clustering"};
inline const std::vector<std::string> kFrameLines = {"frame_updaters", "modification",
                                                     "modification_update", "animation", "export"};

struct Diagnostic {
  std::string pointer;  // JSON pointer into the model ("/components/grid/params/width")
  std::string message;  // what is wrong and what was expected
};

class ModelError : public std::runtime_error {
 public:
  ModelError(std::string file, std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// The message of each problem by its JSON pointer (for tools that annotate the model file).
  std::map<std::string, std::string> by_pointer() const {
    std::map<std::string, std::string> out;
    for (const auto& d : diagnostics_) out[d.pointer] = d.message;
    return out;
  }

 private:
  std::vector<Diagnostic> diagnostics_;
};

struct Instance {
  std::string name;
  std::string type;  // pack.Component
  ResolvedComponent component;
  std::map<std::string, ParamValue> params;  // every parameter of the spec, defaults filled in
  /// Per inlet, in spec order: the instance and outlet index it reads, or nothing (optional inlet).
  struct Source {
    std::string instance;
    std::size_t outlet = 0;
  };
  std::vector<std::optional<Source>> inputs;
};

/// A line the model gives as "ENTRY@VERSION" and the library entry it was resolved to; run.json
/// records them.
struct LibraryLine {
  std::string line, entry;
  std::int64_t version = 0;
  std::string hash;  // the entry's content hash
};

struct Model {
  std::filesystem::path file;
  std::vector<std::string> packs;
  std::map<std::string, Instance> instances;
  std::map<std::string, std::vector<std::string>> lines;
  long long first_frame = 0;
  long long last_frame = 0;
  double frame_rate = 24.0;
  std::string hash;  // of the model's content and the --set overrides
  std::map<std::string, std::filesystem::path>
      inputs;                                  // "inputs", resolved against the model's folder
  std::shared_ptr<const MotionSource> motion;  // inputs["motion"], opened (mapped) at load
  std::vector<LibraryLine> library_lines;      // lines given as "ENTRY@VERSION", resolved
};

/// A model document (JSON text) whose lines given as "ENTRY@VERSION" are written out from the
/// library, with what each resolved to, or the problems (at /lines/NAME) that stopped it.
struct ResolvedLines {
  std::string text;
  std::vector<LibraryLine> lines;
  std::vector<Diagnostic> problems;
};
using LineResolver =
    std::function<ResolvedLines(const std::string& model_text, const PackRegistry& packs)>;

/// Installs what resolves "ENTRY@VERSION" lines (the command's library, library/): the engine
/// itself does not know where a library is. Without one such a line is a problem of the model.
void set_line_resolver(LineResolver resolver);

/// Parameter overrides from the command line: "instance.param" -> text of a JSON value.
using ParamOverrides = std::vector<std::pair<std::string, std::string>>;

/// Input files from the command line: "motion" -> a file, replacing the model's "inputs" entry.
using InputOverrides = std::map<std::string, std::filesystem::path>;

/// Checks a model given as text (an editor's buffer); `file` is where it is or will be saved:
/// the inputs it names are relative to its folder, and messages name it ("(new model)" when
/// empty). Throws ModelError listing every problem.
Model load_model_text(const std::string& text, const std::filesystem::path& file,
                      const PackRegistry& packs, const ParamOverrides& overrides = {},
                      const InputOverrides& inputs = {});

/// Reads and checks a model file; throws ModelError listing every problem.
Model load_model(const std::filesystem::path& file, const PackRegistry& packs,
                 const ParamOverrides& overrides = {}, const InputOverrides& inputs = {});

}  // namespace morphomap::host
