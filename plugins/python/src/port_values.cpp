#include "port_values.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <pybind11/numpy.h>

#include "views.hpp"

namespace morphomap_python {

using morphomap::Cells;
using morphomap::Darts;
using morphomap::Ints;
using morphomap::PointPair;
using morphomap::PointPairs;
using morphomap::PortSlot;
using morphomap::Reals;

bool supported_port_type(const std::string& type) {
  const auto& builtin = morphomap::builtin_port_types();
  return std::find(builtin.begin(), builtin.end(), type) != builtin.end();
}

namespace {

/// Calls f(T{}) for the C++ type T of port type `type` (a built-in one).
template <class F>
decltype(auto) with_port_type(const std::string& type, F&& f) {
  if (type == "bool") return f(bool{});
  if (type == "int") return f(std::int64_t{});
  if (type == "real") return f(double{});
  if (type == "string") return f(std::string{});
  if (type == "vec3") return f(glm::vec3{});
  if (type == "ints") return f(Ints{});
  if (type == "reals") return f(Reals{});
  if (type == "point_pairs") return f(PointPairs{});
  if (type == "darts") return f(Darts{});
  if (type == "cells") return f(Cells{});
  throw std::invalid_argument("port type '" + type + "' is not one the python pack carries");
}

/// numpy.asarray(value); pybind11's accessors read the array's fields unchecked, so null is
/// refused here, where the compiler can see it.
py::array as_array(py::handle value) {
  py::object a = py::module_::import("numpy").attr("asarray")(value);
  if (!a || !py::isinstance<py::array>(a)) throw py::error_already_set();
  return py::reinterpret_borrow<py::array>(a);
}

char kind_of(const py::array& a) {
  const py::dtype d = a.dtype();
  if (!d) throw py::error_already_set();
  return d.kind();
}

/// `a` as a C-contiguous array of T (a copy when it is not one already).
template <class T>
py::array_t<T> contiguous(const py::array& a) {
  auto out = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!out) throw py::error_already_set();
  return out;
}

/// What a value is, for a message: "float", "float64 array of shape (3, 2)".
std::string describe(py::handle value) {
  if (py::isinstance<py::array>(value)) {
    const auto a = py::reinterpret_borrow<py::array>(value);
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    if (a.ndim() == 1) shape += ",";
    return py::str(a.dtype()).cast<std::string>() + " array of shape (" + shape + ")";
  }
  return py::str(value.get_type().attr("__name__")).cast<std::string>();
}

[[noreturn]] void refuse(const std::string& outlet, const std::string& wanted, py::handle value) {
  throw std::invalid_argument("outlet '" + outlet + "' is " + wanted + "; process() gave " +
                              describe(value));
}

/// `value` as an integer array of `columns` columns (1-D when 0), every entry in [lo, hi].
py::array_t<std::int64_t> integer_array(const std::string& outlet, const std::string& wanted,
                                        py::handle value, std::size_t columns, std::int64_t lo,
                                        std::int64_t hi) {
  const py::array a = as_array(value);
  const bool empty = a.size() == 0;
  const char kind = kind_of(a);
  const bool integral = kind == 'i' || kind == 'u' || (empty && kind == 'f');
  const bool shaped = columns == 0
                          ? a.ndim() == 1
                          : (a.ndim() == 2 && a.shape(1) == static_cast<py::ssize_t>(columns)) ||
                                (empty && a.ndim() == 1);
  if (!integral || !shaped) refuse(outlet, wanted, value);
  const auto ints = contiguous<std::int64_t>(a);
  const std::int64_t* data = ints.data();
  for (py::ssize_t i = 0; i < ints.size(); ++i)
    if (data[i] < lo || data[i] > hi)
      throw std::invalid_argument("outlet '" + outlet + "': entry " + std::to_string(data[i]) +
                                  " is out of its range [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
  return ints;
}

constexpr std::int64_t kMaxIndex = std::numeric_limits<std::uint32_t>::max();

PointPairs to_point_pairs(const std::string& outlet, py::handle value) {
  const auto a = integer_array(outlet, "point_pairs (an (N, 2) array of point indices)", value, 2,
                               0, kMaxIndex);
  PointPairs pairs(static_cast<std::size_t>(a.size() / 2));
  const std::int64_t* data = a.data();
  for (std::size_t i = 0; i < pairs.size(); ++i)
    pairs[i] = PointPair{static_cast<std::uint32_t>(data[2 * i]),
                         static_cast<std::uint32_t>(data[2 * i + 1])};
  return pairs;
}

template <class T>
std::vector<T> to_vector(const std::string& outlet, const std::string& wanted, py::handle value,
                         std::int64_t lo, std::int64_t hi) {
  const auto a = integer_array(outlet, wanted, value, 0, lo, hi);
  return std::vector<T>(a.data(), a.data() + a.size());
}

Reals to_reals(const std::string& outlet, py::handle value) {
  const py::array a = as_array(value);
  const char kind = kind_of(a);
  if (a.ndim() != 1 || (kind != 'f' && kind != 'i' && kind != 'u' && a.size() != 0))
    refuse(outlet, "reals (a 1-D array of numbers)", value);
  const auto d = contiguous<double>(a);
  return Reals(d.data(), d.data() + d.size());
}

glm::vec3 to_vec3(const std::string& outlet, py::handle value) {
  const py::array a = as_array(value);
  if (a.ndim() != 1 || a.size() != 3 || (kind_of(a) != 'f' && kind_of(a) != 'i'))
    refuse(outlet, "vec3 (three numbers)", value);
  const auto f = contiguous<float>(a);
  return {f.data()[0], f.data()[1], f.data()[2]};
}

Cells to_cells(const std::string& outlet, py::handle value) {
  const std::string wanted = "cells (a dict {\"dimension\": d, \"darts\": array})";
  if (!py::isinstance<py::dict>(value)) refuse(outlet, wanted, value);
  const auto d = py::reinterpret_borrow<py::dict>(value);
  if (!d.contains("dimension") || !d.contains("darts")) refuse(outlet, wanted, value);
  Cells cells;
  cells.dimension = py::cast<unsigned>(d["dimension"]);
  cells.darts = to_vector<morphomap::Dart>(outlet, wanted, d["darts"], 0, kMaxIndex);
  return cells;
}

template <class T>
T scalar(const std::string& outlet, const std::string& wanted, py::handle value) {
  try {
    return py::cast<T>(value);
  } catch (const py::cast_error&) {
    refuse(outlet, wanted, value);
  }
}

}  // namespace

std::vector<PortSlot> make_slots(const std::vector<morphomap::PortSpec>& ports) {
  std::vector<PortSlot> slots;
  for (const auto& port : ports)
    slots.push_back(
        with_port_type(port.type, [](auto tag) { return PortSlot::make<decltype(tag)>(); }));
  return slots;
}

namespace {

py::object to_python(bool v, py::handle) {
  return py::bool_(v);
}
py::object to_python(std::int64_t v, py::handle) {
  return py::int_(v);
}
py::object to_python(double v, py::handle) {
  return py::float_(v);
}
py::object to_python(const std::string& v, py::handle) {
  return py::str(v);
}
py::object to_python(const glm::vec3& v, py::handle) {
  return py::array_t<float>(3, &v.x);
}
template <class T>
py::object to_python(const std::vector<T>& v, py::handle owner) {
  return view(std::span<const T>(v), owner);
}
py::object to_python(const PointPairs& pairs, py::handle owner) {
  static_assert(sizeof(PointPair) == 2 * sizeof(std::uint32_t), "a pair is two packed indices");
  return view(pairs.empty() ? nullptr : &pairs.front().a, pairs.size(), 2, owner);
}
py::object to_python(const Cells& cells, py::handle owner) {
  py::dict out;
  out["dimension"] = cells.dimension;
  out["darts"] = to_python(cells.darts, owner);
  return out;
}

bool from_python(const std::string& outlet, py::handle value, bool*) {
  const bool numpy_bool = py::isinstance(value, py::module_::import("numpy").attr("bool_"));
  if (!py::isinstance<py::bool_>(value) && !numpy_bool) refuse(outlet, "bool", value);
  return py::cast<bool>(py::bool_(py::reinterpret_borrow<py::object>(value)));
}
std::int64_t from_python(const std::string& outlet, py::handle value, std::int64_t*) {
  return scalar<std::int64_t>(outlet, "int", value);
}
double from_python(const std::string& outlet, py::handle value, double*) {
  return scalar<double>(outlet, "real (a number)", value);
}
std::string from_python(const std::string& outlet, py::handle value, std::string*) {
  if (!py::isinstance<py::str>(value)) refuse(outlet, "string", value);
  return py::cast<std::string>(value);
}
glm::vec3 from_python(const std::string& outlet, py::handle value, glm::vec3*) {
  return to_vec3(outlet, value);
}
Ints from_python(const std::string& outlet, py::handle value, Ints*) {
  return to_vector<std::int64_t>(outlet, "ints (a 1-D integer array)", value,
                                 std::numeric_limits<std::int64_t>::min(),
                                 std::numeric_limits<std::int64_t>::max());
}
Reals from_python(const std::string& outlet, py::handle value, Reals*) {
  return to_reals(outlet, value);
}
Darts from_python(const std::string& outlet, py::handle value, Darts*) {
  return to_vector<morphomap::Dart>(outlet, "darts (a 1-D array of darts)", value, 0, kMaxIndex);
}
PointPairs from_python(const std::string& outlet, py::handle value, PointPairs*) {
  return to_point_pairs(outlet, value);
}
Cells from_python(const std::string& outlet, py::handle value, Cells*) {
  return to_cells(outlet, value);
}

}  // namespace

py::object inlet_value(morphomap::Context& context, std::size_t index, py::handle owner) {
  return with_port_type(context.spec().inlets.at(index).type, [&](auto tag) {
    return to_python(context.inlet<decltype(tag)>(index), owner);
  });
}

py::object outlet_value(morphomap::Context& context, std::size_t index, py::handle owner) {
  return with_port_type(context.spec().outlets.at(index).type, [&](auto tag) {
    return to_python(context.outlet<decltype(tag)>(index), owner);
  });
}

void set_outlet(morphomap::Context& context, std::size_t index, py::handle value) {
  const std::string& name = context.spec().outlets.at(index).name;
  with_port_type(context.spec().outlets.at(index).type, [&](auto tag) {
    using T = decltype(tag);
    context.outlet<T>(index) = from_python(name, value, static_cast<T*>(nullptr));
  });
}

}  // namespace morphomap_python
