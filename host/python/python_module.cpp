// `import morphomap`: open a model, step its engine and read its state as NumPy arrays
// (docs/python.md; docs/design/0022-python-module.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "morphomap/version.hpp"
#include "python_arrays.hpp"
#include "python_errors.hpp"
#include "python_run.hpp"
#include "spec_json.hpp"

namespace morphomap::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

/// One frame's state as it was after the step that made it. Its positions and faces read the
/// engine now, so they refuse once the run has stepped on (StaleFrameError).
struct Frame {
  py::object run;  // the Python Run: keeps the engine alive for the views
  long long number = 0;
  std::uint64_t serial = 0;
  host::MapStatistics statistics;

  Run& engine_run() const { return run.cast<Run&>(); }
  void check_current(const char* what) const {
    if (engine_run().serial() == serial) return;
    throw_stale("frame " + std::to_string(number) + "'s " + what +
                ": the run has stepped on since; copy an array (numpy.array(a)) to keep it");
  }
};

Frame frame_now(const py::object& run_object) {
  Run& run = run_object.cast<Run&>();
  return Frame{run_object, run.frame(), run.serial(), run.engine().map_statistics()};
}

py::array frame_positions(const Frame& f) {
  f.check_current("positions");
  std::vector<glm::vec3>* column = f.engine_run().positions_column();
  if (!column) return positions_view({}, f.run);
  return positions_view(*column, f.run);
}

py::tuple frame_faces(const Frame& f) {
  f.check_current("faces");
  return faces_arrays(f.engine_run().faces());
}

py::tuple frame_cells(const Frame& f) {
  return py::cast(f.statistics.cells);
}

/// run.frames(): each next() runs the rest of the frame in progress or the next whole frame.
struct FrameIterator {
  py::object run;
  Frame next() {
    if (!run.cast<Run&>().step_frame()) throw py::stop_iteration();
    return frame_now(run);
  }
};

bool step(Run& run, const std::string& unit, const std::optional<std::string>& line,
          const std::optional<std::string>& component) {
  if (line && component) throw py::value_error("step: give line= or component=, not both");
  if (line) return run.step_to_end_of_line(*line);
  if (component) return run.step_past(*component);
  if (unit == "frame") return run.step_frame();
  if (unit == "line") return run.step_line();
  if (unit == "component") return run.step_component();
  throw py::value_error("step: unit '" + unit + "' is not one of frame, line, component");
}

py::object outlet(Run& run, const std::string& instance, const std::string& name) {
  try {
    return port_value(run.engine().outlet(instance, name));
  } catch (const std::out_of_range& e) {
    throw py::key_error(e.what());
  }
}

py::dict position(Run& run) {
  const host::EnginePosition p = run.engine().position();
  py::dict out;
  out["initialised"] = p.initialised;
  out["done"] = p.done;
  out["frame"] = p.frame;
  out["line"] = p.line;
  out["index"] = p.index;
  out["instance"] = p.instance;
  return out;
}

py::object from_json(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

OpenOptions open_options(const py::dict& set, const std::map<std::string, fs::path>& inputs,
                         const std::vector<fs::path>& plugins, const std::optional<fs::path>& out,
                         const std::optional<std::vector<long long>>& frames, bool check) {
  OpenOptions o;
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& [key, value] : set)
    o.set.emplace_back(py::str(key), dumps(value).cast<std::string>());
  o.inputs = host::InputOverrides(inputs.begin(), inputs.end());
  o.plugins = plugins;
  if (out) o.out = *out;
  if (frames) {
    if (frames->size() != 2 && frames->size() != 3)
      throw py::value_error("frames: give (first, last) or (first, last, step)");
    o.first = (*frames)[0];
    o.last = (*frames)[1];
    if (frames->size() == 3) o.frame_step = (*frames)[2];
    if (o.frame_step < 1 || *o.last < *o.first)
      throw py::value_error("frames: expected first <= last and step >= 1");
  }
  o.check = check;
  return o;
}

std::shared_ptr<Run> open_run(const fs::path& model, const py::dict& set,
                              const std::map<std::string, fs::path>& inputs,
                              const std::vector<fs::path>& plugins,
                              const std::optional<fs::path>& out,
                              const std::optional<std::vector<long long>>& frames, bool check) {
  return std::make_shared<Run>(model, open_options(set, inputs, plugins, out, frames, check));
}

void bind_frame(py::module_& m) {
  py::class_<Frame>(m, "Frame", "One frame's state, as it was after the step that made it.")
      .def_readonly("number", &Frame::number)
      .def_property_readonly("positions", &frame_positions,
                             "float32 (V, 3), one row per vertex cell id: a read-only view on the "
                             "engine's memory, valid until the run steps again")
      .def_property_readonly(
          "faces", &frame_faces,
          "(offsets, indices), int32: face f is indices[offsets[f]:offsets[f+1]]")
      .def_property_readonly("cells", &frame_cells,
                             "cells per dimension 0..n, then connected components")
      .def_property_readonly("components",
                             [](const Frame& f) {
                               const auto& cells = f.statistics.cells;
                               return cells.empty() ? std::size_t{0} : cells.back();
                             })
      .def_property_readonly("darts", [](const Frame& f) { return f.statistics.darts; })
      .def("__repr__",
           [](const Frame& f) { return "<morphomap.Frame " + std::to_string(f.number) + ">"; });
  py::class_<FrameIterator>(m, "FrameIterator")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &FrameIterator::next);
}

void bind_run(py::module_& m) {
  py::class_<Run, std::shared_ptr<Run>>(m, "Run", "A loaded model and the engine that runs it.")
      .def(
          "frames", [](py::object self) { return FrameIterator{std::move(self)}; },
          "Steps the engine frame by frame, yielding each Frame.")
      .def("step", &step, py::arg("unit") = "frame", py::arg("line") = py::none(),
           py::arg("component") = py::none(),
           "One frame, line or component; line=NAME runs to the end of that line, component=NAME "
           "until that instance has run. False once the last frame has run.")
      .def_property_readonly(
          "current", [](py::object self) { return frame_now(self); }, "The state now, as a Frame.")
      .def("outlet", &outlet, py::arg("instance"), py::arg("outlet"),
           "An outlet's current value (a copy): NumPy where it is numeric.")
      .def_property_readonly("position", &position, "What the engine runs next.")
      .def_property_readonly("frame_count", [](Run& r) { return r.engine().frame_count(); })
      .def_property_readonly("lines", [](const Run& r) { return r.model().lines; })
      .def_property_readonly("instances", [](const Run& r) {
        std::map<std::string, std::string> out;
        for (const auto& [name, instance] : r.model().instances) out[name] = instance.type;
        return out;
      });
}

}  // namespace

PYBIND11_MODULE(morphomap, m) {
  m.doc() = "MorphoMap: run and inspect models from Python (docs/python.md)";
  m.attr("__version__") = MORPHOMAP_VERSION_STRING;
  register_errors(m);
  bind_frame(m);
  bind_run(m);
  m.def("open", &open_run, py::arg("model"), py::arg("set") = py::dict(),
        py::arg("inputs") = std::map<std::string, fs::path>{},
        py::arg("plugins") = std::vector<fs::path>{}, py::arg("out") = py::none(),
        py::arg("frames") = py::none(), py::arg("check") = false,
        "Loads and checks a model; raises ModelError with every problem.");
  m.def(
      "components",
      [](const std::vector<fs::path>& plugins) {
        return from_json(host::all_specs_json(registry_for(plugins)));
      },
      py::arg("plugins") = std::vector<fs::path>{}, "Every loaded pack's components, as dicts.");
}

}  // namespace morphomap::python
