#pragma once
// Port values between the engine and Python. An inlet is shown as a NumPy view (no copy) on the
// value it reads; an outlet is set from a Python value, converted once into the port's C++ type,
// or refused with a message naming the outlet, its type and what was given.

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "morphomap/component/component.hpp"
#include "morphomap/component/ports.hpp"
#include "morphomap/component/spec.hpp"

namespace morphomap_python {

namespace py = pybind11;

/// Whether the python pack can carry a port of this type (the SDK's built-in types).
bool supported_port_type(const std::string& type);
/// A fresh value of each port's type, in order (what the engine asks of a pack).
std::vector<morphomap::PortSlot> make_slots(const std::vector<morphomap::PortSpec>& ports);

/// Inlet `index` of the call in progress: bool, int, real, string as Python scalars; vec3
/// float32 (3,) (a copy); ints int64, reals float64, darts uint32, point_pairs uint32 (N, 2) as
/// read-only views held by `owner`; cells as {"dimension": d, "darts": view}.
py::object inlet_value(morphomap::Context& context, std::size_t index, py::handle owner);
/// Outlet `index`'s value now, as inlet_value shows an inlet.
py::object outlet_value(morphomap::Context& context, std::size_t index, py::handle owner);
/// Writes `value` into outlet `index`, converted to its type; throws std::invalid_argument (what
/// the outlet is and what it was given) when it does not convert exactly.
void set_outlet(morphomap::Context& context, std::size_t index, py::handle value);

}  // namespace morphomap_python
