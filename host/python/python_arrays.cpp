#include "python_arrays.hpp"

#include <algorithm>
#include <any>
#include <cstdint>
#include <string>
#include <vector>

namespace morphomap::python {

namespace py = pybind11;

namespace {

template <class T>
py::array_t<T> copy_1d(std::span<const T> values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

template <class From, class To>
py::array_t<To> convert_1d(std::span<const From> values) {
  py::array_t<To> out(static_cast<py::ssize_t>(values.size()));
  std::transform(values.begin(), values.end(), out.mutable_data(),
                 [](From v) { return static_cast<To>(v); });
  return out;
}

py::array point_pairs_array(const PointPairs& pairs) {
  py::array_t<std::uint32_t> out({static_cast<py::ssize_t>(pairs.size()), py::ssize_t{2}});
  std::uint32_t* data = out.mutable_data();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    data[2 * i] = pairs[i].a;
    data[2 * i + 1] = pairs[i].b;
  }
  return out;
}

py::array vec3_array(const glm::vec3& v) {
  py::array_t<float> out(3);
  std::copy(&v.x, &v.x + 3, out.mutable_data());
  return out;
}

}  // namespace

py::array positions_view(std::span<const glm::vec3> positions, py::handle owner) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "glm::vec3 is three packed floats");
  const auto n = static_cast<py::ssize_t>(positions.size());
  const py::ssize_t row = sizeof(glm::vec3), column = sizeof(float);
  // `owner` becomes the array's base: the run (and its engine) lives as long as the view.
  py::array view(py::dtype::of<float>(), {n, py::ssize_t{3}}, {row, column},
                 positions.empty() ? nullptr : &positions.front().x, owner);
  // Read-only: after a step that grows the map the column may have moved, and a write through
  // an old view must not land in freed memory (docs/python.md, "Views").
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

py::tuple faces_arrays(const Faces& faces) {
  return py::make_tuple(convert_1d<std::uint32_t, std::int32_t>(faces.offsets),
                        convert_1d<std::uint32_t, std::int32_t>(faces.indices));
}

py::object port_value(const PortSlot& slot) {
  const std::any& v = slot.value;
  if (const auto* b = std::any_cast<bool>(&v)) return py::bool_(*b);
  if (const auto* i = std::any_cast<std::int64_t>(&v)) return py::int_(*i);
  if (const auto* r = std::any_cast<double>(&v)) return py::float_(*r);
  if (const auto* s = std::any_cast<std::string>(&v)) return py::str(*s);
  if (const auto* p = std::any_cast<glm::vec3>(&v)) return vec3_array(*p);
  if (const auto* is = std::any_cast<Ints>(&v)) return copy_1d<std::int64_t>(*is);
  if (const auto* rs = std::any_cast<Reals>(&v)) return copy_1d<double>(*rs);
  if (const auto* ds = std::any_cast<Darts>(&v)) return copy_1d<Dart>(*ds);
  if (const auto* pp = std::any_cast<PointPairs>(&v)) return point_pairs_array(*pp);
  if (const auto* cs = std::any_cast<Cells>(&v)) {
    py::dict out;
    out["dimension"] = cs->dimension;
    out["darts"] = copy_1d<Dart>(cs->darts);
    return out;
  }
  throw py::type_error("an outlet of port type '" + slot.type +
                       "' has no Python form (a pack's own type); the built-in types do");
}

}  // namespace morphomap::python
