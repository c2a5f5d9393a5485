#pragma once
// NumPy arrays over the engine's memory, copying nothing: the array's base is `owner` (the
// component's ctx), and it is read-only unless the component's spec lets it write there.

#include <cstdint>
#include <span>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace morphomap_python {

namespace py = pybind11;

/// A (rows, columns) array of T over `data` (row-major, `columns` values a row); 1-D when
/// columns == 0.
template <class T>
py::array view(const T* data, std::size_t rows, std::size_t columns, py::handle owner,
               bool writable = false) {
  const auto n = static_cast<py::ssize_t>(rows);
  const auto item = static_cast<py::ssize_t>(sizeof(T));
  // NumPy wants a pointer even for an empty array; a static T is never read through it.
  static const T empty{};
  T* at = const_cast<T*>(data ? data : &empty);
  py::array out = columns == 0
                      ? py::array(py::dtype::of<T>(), {n}, {item}, at, owner)
                      : py::array(py::dtype::of<T>(), {n, static_cast<py::ssize_t>(columns)},
                                  {item * static_cast<py::ssize_t>(columns), item}, at, owner);
  if (!writable) out.attr("setflags")(py::arg("write") = false);
  return out;
}

template <class T>
py::array view(std::span<const T> values, py::handle owner) {
  return view(values.data(), values.size(), 0, owner);
}

}  // namespace morphomap_python
