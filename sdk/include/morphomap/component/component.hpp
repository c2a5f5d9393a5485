#pragma once
// The component API: a component is created once per instance in a model and its process() is
// called once per execution step, never once per element.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <span>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/component/spec.hpp"
#include "morphomap/component/state_archive.hpp"
#include "morphomap/io/file_sink.hpp"
#include "morphomap/motion/afs.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

class BackgroundWriter;

/// The frame clock: which frame runs, out of which range.
struct FrameClock {
  long long first = 0;
  long long last = 0;
  long long current = 0;
  double rate = 24.0;  // frames per second
};

/// The state variables shared by the components of a model.
struct State {
  std::shared_ptr<const MotionSource> motion;  // the model's "inputs": {"motion": FILE}, if any
  std::optional<GMap> gmap;
  Clusters clusters;
  FrameClock frame;
  std::filesystem::path output_dir;
  /// The model's other inputs by name ("mesh": a file for a builder), resolved against the model's
  /// folder.
  std::map<std::string, std::filesystem::path> input_files;
  /// Where Context::write_file queues frame files when the run writes them off the frame loop
  /// (RunOptions::background_writes); none: they are written at once.
  std::shared_ptr<BackgroundWriter> writer;
};

/// Thrown by a component: the engine adds the instance name and the frame.
class ComponentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a component whose inputs do not fit each other (a point cache of another mesh, a
/// cache that is not the mesh at rest): a problem of the user's data rather than of the
/// component, which the command reports as bad input data (exit 3).
class InputMismatchError : public ComponentError {
 public:
  using ComponentError::ComponentError;
};

class Context {
 public:
  Context(std::string instance, const ComponentSpec& spec,
          const std::map<std::string, ParamValue>& params, State& state,
          std::span<const PortSlot* const> inlets = {}, std::span<PortSlot> outlets = {},
          std::span<const std::uint8_t> outlets_required = {})
      : instance_(std::move(instance)),
        spec_(spec),
        params_(params),
        state_(state),
        inlets_(inlets),
        outlets_(outlets),
        required_(outlets_required) {}

  const std::string& instance() const { return instance_; }
  const ComponentSpec& spec() const { return spec_; }

  bool param_bool(const std::string& name) const { return get<bool>(name); }
  std::int64_t param_int(const std::string& name) const { return get<std::int64_t>(name); }
  double param_real(const std::string& name) const { return get<double>(name); }
  const std::string& param_string(const std::string& name) const { return get<std::string>(name); }
  glm::vec3 param_vec3(const std::string& name) const { return get<glm::vec3>(name); }
  const std::vector<std::int64_t>& param_ints(const std::string& name) const {
    return get<std::vector<std::int64_t>>(name);
  }
  const std::vector<double>& param_reals(const std::string& name) const {
    return get<std::vector<double>>(name);
  }
  const std::vector<std::string>& param_strings(const std::string& name) const {
    return get<std::vector<std::string>>(name);
  }
  const std::vector<IntPair>& param_pairs(const std::string& name) const {
    return get<std::vector<IntPair>>(name);
  }

  /// The value on inlet `index` (in spec order), read from the outlet it is wired to.
  template <class T>
  const T& inlet(std::size_t index) const {
    if (index >= inlets_.size() || !inlets_[index])
      throw ComponentError("inlet #" + std::to_string(index) + " is not wired");
    const T* v = std::any_cast<T>(&inlets_[index]->value);
    if (!v)
      throw port_type_error(spec_.inlets.at(index).name, PortType<T>::name, inlets_[index]->type);
    return *v;
  }
  /// The value of outlet `index`; it keeps what was written until the component writes it again.
  template <class T>
  T& outlet(std::size_t index) {
    if (index >= outlets_.size())
      throw ComponentError("outlet #" + std::to_string(index) + " does not exist");
    T* v = std::any_cast<T>(&outlets_[index].value);
    if (!v)
      throw port_type_error(spec_.outlets.at(index).name, PortType<T>::name, outlets_[index].type);
    return *v;
  }
  /// Whether anything reads outlet `index` in this run (an inlet is wired to it, or the caller
  /// asked for it): an outlet nobody reads may be left as it is, as Blender's nodes skip outputs
  /// that are not required. True for every outlet unless the run says otherwise.
  bool outlet_required(std::size_t index) const {
    return required_.empty() || (index < required_.size() && required_[index]);
  }
  bool outlet_required(const std::string& name) const {
    return outlet_required(port_index(spec_.outlets, name, "outlet"));
  }
  template <class T>
  const T& inlet(const std::string& name) const {
    return inlet<T>(port_index(spec_.inlets, name, "inlet"));
  }
  template <class T>
  T& outlet(const std::string& name) {
    return outlet<T>(port_index(spec_.outlets, name, "outlet"));
  }

  State& state() { return state_; }
  const FrameClock& frame() const { return state_.frame; }
  /// The map; a ComponentError if no earlier step built one.
  GMap& gmap();
  /// The motion (AFS); a ComponentError if the spec does not read motion or the model has none.
  const MotionSource& motion() const;
  /// Replaces the motion (a simulator in an initial line); the spec must declare that it writes
  /// motion.
  void set_motion(std::shared_ptr<const MotionSource> motion);
  /// The clusters; the spec must declare clusters in its reads or writes.
  Clusters& clusters();

  /// Replaces the map (builders); the spec must declare that it writes gmap.
  void set_gmap(GMap map);
  const std::filesystem::path& output_dir() const { return state_.output_dir; }
  /// Writes `bytes` to `file` whole (write_atomically). With the run's background writer the
  /// bytes are copied and the frame goes on while they are written, in the order given; a failure
  /// then fails the run at this frame and component. Without, they are written now (WriteError).
  void write_file(const std::filesystem::path& file, std::string_view bytes);
  /// write_file as a FileSink, for the writers that take one; valid while this context is.
  FileSink file_sink() {
    return [this](const std::filesystem::path& file, std::string_view bytes) {
      write_file(file, bytes);
    };
  }

  /// Control flow only: continue the line at the step `offset` places from this one (+1 is the
  /// next step, as if no jump; +k skips k - 1 steps; -k goes back k steps).
  void request_jump(long long offset);
  const std::optional<long long>& jump_request() const { return jump_; }

 private:
  template <class T>
  const T& get(const std::string& name) const {
    const auto it = params_.find(name);
    if (it == params_.end()) throw ComponentError("no parameter '" + name + "'");
    if (const T* v = std::get_if<T>(&it->second)) return *v;
    throw ComponentError("parameter '" + name + "' is a " + to_string(type_of(it->second)));
  }

  static std::size_t port_index(const std::vector<PortSpec>& ports, const std::string& name,
                                const char* kind);
  static ComponentError port_type_error(const std::string& port, const char* wanted,
                                        const std::string& held);

  std::string instance_;
  const ComponentSpec& spec_;
  const std::map<std::string, ParamValue>& params_;
  State& state_;
  std::span<const PortSlot* const> inlets_;
  std::span<PortSlot> outlets_;
  std::span<const std::uint8_t> required_;  // per outlet; empty: all
  std::optional<long long> jump_;
};

/// How a component takes part in a checkpoint (docs/design/0007-checkpoint-and-resume.md).
enum class Persistence : std::uint8_t {
  undeclared,  ///< it may keep something between frames and does not say: a checkpoint is refused
  stateless,   ///< a fresh instance behaves exactly as this one would from here: nothing to save
  saved,       ///< save_state / load_state carry what it keeps between frames
};

class Component {
 public:
  virtual ~Component() = default;
  virtual void process(Context& context) = 0;
  /// For a snippet's class, derived at compile time by MORPHOMAP_COMPONENT
  /// (component_registration.hpp): no members of its own or `persistence_kind = stateless` =
  /// stateless; save_state and load_state defined = saved; `persistence_kind = undeclared` = a
  /// checkpoint is refused.
  virtual Persistence persistence() const { return Persistence::undeclared; }
  /// Called between frames only; load_state on a freshly created instance, with what save_state
  /// wrote, must make it behave as the saved one would have.
  virtual void save_state(StateWriter& /*archive*/) const {}
  virtual void load_state(StateReader& /*archive*/) {}
};

}  // namespace morphomap
