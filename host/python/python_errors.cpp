#include "python_errors.hpp"

#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "morphomap/host/engine.hpp"
#include "morphomap/host/model.hpp"

namespace morphomap::python {

namespace py = pybind11;

namespace {

// Owned by the module (added to it as attributes); these are borrowed for the translator.
PyObject* error_type = nullptr;
PyObject* model_error_type = nullptr;
PyObject* run_error_type = nullptr;
PyObject* frame_range_error_type = nullptr;
PyObject* checkpoint_error_type = nullptr;
PyObject* stale_frame_error_type = nullptr;

PyObject* add_type(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string qualified = std::string("morphomap.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

/// Raises `type(message)` with `attributes` set on the instance.
void raise(PyObject* type, const char* message, const py::dict& attributes = {}) {
  py::object instance = py::reinterpret_borrow<py::object>(type)(message);
  for (const auto& [key, value] : attributes) py::setattr(instance, key, value);
  PyErr_SetObject(type, instance.ptr());
}

py::list diagnostics_list(const host::ModelError& e) {
  py::list out;
  for (const auto& d : e.diagnostics()) out.append(py::make_tuple(d.pointer, d.message));
  return out;
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const host::ModelError& e) {
    py::dict a;
    a["diagnostics"] = diagnostics_list(e);
    raise(model_error_type, e.what(), a);
  } catch (const host::RunError& e) {
    py::dict a;
    a["frame"] = e.frame();
    a["instance"] = e.instance();
    raise(run_error_type, e.what(), a);
  } catch (const host::FrameRangeError& e) {
    raise(frame_range_error_type, e.what());
  } catch (const host::CheckpointError& e) {
    raise(checkpoint_error_type, e.what());
  }
}

}  // namespace

void register_errors(py::module_& m) {
  error_type = add_type(m, "Error", PyExc_Exception, "Every error of the morphomap module.");
  model_error_type = add_type(m, "ModelError", error_type,
                              "The model does not load: every problem, each with its JSON "
                              "pointer; .diagnostics is a list of (pointer, message).");
  run_error_type =
      add_type(m, "RunError", error_type, "A component failed: .frame and .instance say where.");
  const py::tuple range_bases =
      py::make_tuple(py::handle(error_type), py::handle(PyExc_ValueError));
  frame_range_error_type = add_type(m, "FrameRangeError", range_bases.ptr(),
                                    "The frames asked for go past the motion's last frame.");
  checkpoint_error_type = add_type(m, "CheckpointError", error_type, "A checkpoint problem.");
  stale_frame_error_type = add_type(m, "StaleFrameError", error_type,
                                    "The run has stepped past this frame: its views would show "
                                    "another frame. Copy an array to keep it.");
  py::register_exception_translator(&translate);
}

void throw_stale(const std::string& message) {
  PyErr_SetString(stale_frame_error_type, message.c_str());
  throw py::error_already_set();
}

}  // namespace morphomap::python
