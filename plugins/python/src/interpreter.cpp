#include "interpreter.hpp"

#include <dlfcn.h>

#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <pybind11/embed.h>  // Python.h with the embedding API

namespace morphomap_python {

namespace py = pybind11;

namespace {

/// The pack is loaded RTLD_LOCAL, and so is the libpython it links: NumPy's extension modules,
/// which do not link libpython, would not find its symbols. It is made global before Python runs.
void make_libpython_global() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&Py_InitializeFromConfig), &info) == 0 || !info.dli_fname)
    throw std::runtime_error("the python pack cannot find the libpython it was linked with");
  if (!dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL))
    throw std::runtime_error(std::string("the python pack cannot load ") + info.dli_fname + ": " +
                             dlerror());
}

void check(const PyStatus& status) {
  if (PyStatus_Exception(status))
    throw std::runtime_error(std::string("Python does not start: ") +
                             (status.err_msg ? status.err_msg : "?"));
}

/// Python as /usr/bin/python3 (the interpreter the pack is built for) would start: its prefix,
/// its site-packages, PYTHONPATH; no signal handlers (Ctrl-C stays the host's).
void start_python() {
  make_libpython_global();
  PyConfig config;
  PyConfig_InitPythonConfig(&config);
  config.install_signal_handlers = 0;
  try {
    check(PyConfig_SetBytesString(&config, &config.program_name, MORPHOMAP_PYTHON_EXECUTABLE));
    check(Py_InitializeFromConfig(&config));
  } catch (...) {
    PyConfig_Clear(&config);
    throw;
  }
  PyConfig_Clear(&config);
  PyEval_SaveThread();  // the GIL is taken per call from now on
}

}  // namespace

void ensure_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!Py_IsInitialized()) start_python();  // else a Python process: its interpreter, its GIL
  });
}

namespace {

std::string text_of(py::handle value) {
  return py::str(value).cast<std::string>();
}

std::string syntax_error(const py::error_already_set& error) {
  const py::object v = error.value();
  const std::string file = v.attr("filename").is_none() ? "?" : text_of(v.attr("filename"));
  const std::string line = v.attr("lineno").is_none() ? "?" : text_of(v.attr("lineno"));
  return file + ":" + line + ": " + text_of(error.type().attr("__name__")) + ": " +
         text_of(v.attr("msg"));
}

}  // namespace

std::string describe(const py::error_already_set& error) {
  if (error.matches(PyExc_SyntaxError)) return syntax_error(error);
  // the traceback's last line, as Python prints it: "ValueError: bad"
  const py::list lines =
      py::module_::import("traceback").attr("format_exception_only")(error.type(), error.value());
  std::string last = lines.empty() ? "?" : text_of(lines[lines.size() - 1]);
  while (!last.empty() && last.back() == '\n') last.pop_back();
  if (error.trace().is_none()) return last;
  const py::list frames = py::module_::import("traceback").attr("extract_tb")(error.trace());
  if (frames.empty()) return last;
  const py::object at = frames[frames.size() - 1];
  return last + " (" + text_of(at.attr("filename")) + ":" + text_of(at.attr("lineno")) + ", in " +
         text_of(at.attr("name")) + ")";
}

py::object load_module(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::stringstream source;
  source << in.rdbuf();
  py::object module = py::module_::import("types").attr("ModuleType")(file.stem().string());
  module.attr("__file__") = file.string();
  // the component's folder on sys.path (once, at the end), so its .py can import the modules
  // beside it as a script can; folders on the path before it win, as for any import
  py::list path = py::module_::import("sys").attr("path");
  const py::str folder(std::filesystem::absolute(file).parent_path().string());
  if (!path.contains(folder)) path.append(folder);
  try {
    const py::object code =
        py::module_::import("builtins").attr("compile")(source.str(), file.string(), "exec");
    py::module_::import("builtins").attr("exec")(code, module.attr("__dict__"));
  } catch (const py::error_already_set& e) {
    throw std::runtime_error(e.matches(PyExc_SyntaxError) ? describe(e)
                                                          : file.string() + ": " + describe(e));
  }
  if (!py::hasattr(module, "process") || !PyCallable_Check(module.attr("process").ptr()))
    throw std::runtime_error(file.string() +
                             ": has no function process(ctx), which the engine calls every step");
  return module;
}

}  // namespace morphomap_python
