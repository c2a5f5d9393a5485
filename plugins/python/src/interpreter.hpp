#pragma once
// The Python interpreter the components run in: the host's own when the pack is loaded into a
// Python process (import morphomap, Blender), else one embedded on first use, which is never
// finalised (NumPy cannot be loaded twice into one process). Every call into Python holds the GIL.

#include <filesystem>
#include <string>

#include <pybind11/pybind11.h>

namespace morphomap_python {

/// Starts the embedded interpreter if there is none yet, and releases its GIL so that any thread
/// may take it with pybind11::gil_scoped_acquire.
void ensure_interpreter();

/// The Python exception in flight as one line: "ValueError: bad (Foo.py:12, in process)", the
/// last line of its traceback and where it was raised; a SyntaxError as "Foo.py:3: SyntaxError:
/// invalid syntax".
std::string describe(const pybind11::error_already_set& error);

/// A fresh module executing `file` (its own globals: one per component instance); throws
/// std::runtime_error naming the file (and line) when it does not compile or run.
pybind11::object load_module(const std::filesystem::path& file);

}  // namespace morphomap_python
