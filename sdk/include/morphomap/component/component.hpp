#pragma once
// The component API: a component is created once per instance in a model and its process() is
// called once per execution step, never once per element.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "morphomap/component/spec.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The frame clock: which frame runs, out of which range.
struct FrameClock {
  long long first = 0;
  long long last = 0;
  long long current = 0;
  double rate = 24.0;  // frames per second
};

/// The state variables shared by the components of a model.
struct State {
  std::optional<GMap> gmap;
  FrameClock frame;
  std::filesystem::path output_dir;
};

/// Thrown by a component: the engine adds the instance name and the frame.
class ComponentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Context {
 public:
  Context(std::string instance, const ComponentSpec& spec, const std::map<std::string, ParamValue>& params,
          State& state)
      : instance_(std::move(instance)), spec_(spec), params_(params), state_(state) {}

  const std::string& instance() const { return instance_; }
  const ComponentSpec& spec() const { return spec_; }

  bool param_bool(const std::string& name) const { return get<bool>(name); }
  std::int64_t param_int(const std::string& name) const { return get<std::int64_t>(name); }
  double param_real(const std::string& name) const { return get<double>(name); }
  const std::string& param_string(const std::string& name) const { return get<std::string>(name); }

  State& state() { return state_; }
  const FrameClock& frame() const { return state_.frame; }
  /// The map; a ComponentError if no earlier step built one.
  GMap& gmap();
  void set_gmap(GMap map) { state_.gmap = std::move(map); }
  const std::filesystem::path& output_dir() const { return state_.output_dir; }

 private:
  template <class T>
  const T& get(const std::string& name) const {
    const auto it = params_.find(name);
    if (it == params_.end()) throw ComponentError("no parameter '" + name + "'");
    if (const T* v = std::get_if<T>(&it->second)) return *v;
    throw ComponentError("parameter '" + name + "' is a " + to_string(type_of(it->second)));
  }

  std::string instance_;
  const ComponentSpec& spec_;
  const std::map<std::string, ParamValue>& params_;
  State& state_;
};

class Component {
 public:
  virtual ~Component() = default;
  virtual void process(Context& context) = 0;
};

}  // namespace morphomap
