#pragma once
// The engine's values as Python objects: NumPy arrays for the numeric ones. Positions are a view
// on the engine's memory (read-only, kept alive by the run object); everything else is a copy.

#include <span>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <glm/vec3.hpp>

#include "morphomap/component/ports.hpp"
#include "python_run.hpp"

namespace morphomap::python {

/// A read-only float32 (V, 3) array on `positions`, holding `owner` (the run) alive.
pybind11::array positions_view(std::span<const glm::vec3> positions, pybind11::handle owner);

/// (offsets, indices), both int32 copies: face f is indices[offsets[f]:offsets[f + 1]].
pybind11::tuple faces_arrays(const Faces& faces);

/// An outlet's value: bool, int, real and string as Python scalars; vec3, ints, reals, darts as
/// 1-D arrays; point_pairs as an (N, 2) uint32 array; cells as {"dimension", "darts"}. A pack's
/// own port type raises TypeError naming it.
pybind11::object port_value(const PortSlot& slot);

}  // namespace morphomap::python
