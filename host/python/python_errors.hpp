#pragma once
// The module's exceptions: the engine's errors become Python exceptions carrying the command
// line's located messages, with the parts a script acts on as attributes (a ModelError's
// diagnostics, a RunError's frame and instance).

#include <pybind11/pybind11.h>

namespace morphomap::python {

/// Adds Error, ModelError, RunError, FrameRangeError, CheckpointError and StaleFrameError to
/// `module` and translates the engine's exceptions into them.
void register_errors(pybind11::module_& module);

/// Raised by a Frame whose run has stepped on (its views would show another frame).
[[noreturn]] void throw_stale(const std::string& message);

}  // namespace morphomap::python
