#pragma once
// `ctx`, what a Python component's process(ctx) is given: its parameters, inlets, outlets and the
// state its spec declares, the numeric parts as NumPy views on the engine's memory. One ctx object
// lives as long as the component; it is bound to the engine's Context for one call of process()
// at a time, and refuses to be used outside one.

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "morphomap/component/component.hpp"

namespace morphomap_python {

namespace py = pybind11;

/// What every part of a ctx reads: the engine's Context while process() runs, else null.
struct CallState {
  morphomap::Context* context = nullptr;
  std::string type;  // "python.Name", for messages

  /// The Context of the call in progress; throws RuntimeError outside process().
  morphomap::Context& now() const;
};

/// Registers the ctx classes in the module `morphomap_component` (once per interpreter) and
/// returns a new ctx over `state`.
py::object make_context(const std::shared_ptr<CallState>& state);

}  // namespace morphomap_python
