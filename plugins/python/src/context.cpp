#include "context.hpp"

#include <stdexcept>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "morphomap/topology/grid_builders.hpp"
#include "port_values.hpp"
#include "views.hpp"

namespace morphomap_python {

using morphomap::Context;

morphomap::Context& CallState::now() const {
  if (!context)
    throw std::runtime_error(type +
                             ": ctx is only valid during process(); copy what you keep "
                             "(numpy.array(view))");
  return *context;
}

namespace {

/// One part of a ctx (its params, inlets, ...): the call's state and the ctx object, which the
/// views it makes hold as their base.
struct Part {
  std::shared_ptr<CallState> state;
  py::object owner;
  Context& now() const { return state->now(); }
};
struct Ctx {
  std::shared_ptr<CallState> state;
};
struct Params : Part {};
struct Inlets : Part {};
struct Outlets : Part {};
struct Motion : Part {};
struct ClusterArrays : Part {};
struct MapArrays : Part {};

/// "a, b, c" of the ports' or parameters' names, or "none".
template <class Specs>
std::string names_of(const Specs& specs) {
  std::string names;
  for (const auto& p : specs) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? "none" : names;
}

std::size_t port_index(const Part& part, const std::vector<morphomap::PortSpec>& ports,
                       const std::string& name, const char* kind, const char* verb) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == name) return i;
  throw py::attribute_error(std::string("process() ") + verb + " " + kind + " '" + name +
                            "', which the spec of " + part.state->type + " does not have (its " +
                            kind + "s: " + names_of(ports) + ")");
}

py::object param_value(const Context& c, const morphomap::ParamSpec& p) {
  using morphomap::ParamType;
  switch (p.type) {
    case ParamType::boolean:
      return py::bool_(c.param_bool(p.name));
    case ParamType::integer:
      return py::int_(c.param_int(p.name));
    case ParamType::real:
      return py::float_(c.param_real(p.name));
    case ParamType::vec3: {
      const glm::vec3 v = c.param_vec3(p.name);
      return py::make_tuple(v.x, v.y, v.z);
    }
    case ParamType::ints:
      return py::cast(c.param_ints(p.name));
    case ParamType::reals:
      return py::cast(c.param_reals(p.name));
    case ParamType::strings:
      return py::cast(c.param_strings(p.name));
    case ParamType::pairs:
      return py::cast(c.param_pairs(p.name));
    default:
      return py::str(c.param_string(p.name));  // string, enumeration
  }
}

py::object param(const Params& self, const std::string& name) {
  const Context& c = self.now();
  if (const auto* p = c.spec().param(name)) return param_value(c, *p);
  throw py::attribute_error("the spec of " + self.state->type + " has no parameter '" + name +
                            "' (its parameters: " + names_of(c.spec().params) + ")");
}

void bind_params(py::module_& m) {
  py::class_<Params>(m, "Params")
      .def("__getattr__", &param)
      .def("__getitem__", &param)
      .def("__contains__", [](const Params& self, const std::string& name) {
        return self.now().spec().param(name) != nullptr;
      });
}

void bind_ports(py::module_& m) {
  const auto inlet = [](const Inlets& self, const std::string& name) {
    Context& c = self.now();
    return inlet_value(c, port_index(self, c.spec().inlets, name, "inlet", "read"), self.owner);
  };
  py::class_<Inlets>(m, "Inlets").def("__getattr__", inlet).def("__getitem__", inlet);
  const auto get = [](const Outlets& self, const std::string& name) {
    Context& c = self.now();
    return outlet_value(c, port_index(self, c.spec().outlets, name, "outlet", "read"), self.owner);
  };
  const auto set = [](const Outlets& self, const std::string& name, py::handle value) {
    Context& c = self.now();
    set_outlet(c, port_index(self, c.spec().outlets, name, "outlet", "set"), value);
  };
  py::class_<Outlets>(m, "Outlets")
      .def("__getattr__", get)
      .def("__getitem__", get)
      .def("__setattr__", set)
      .def("__setitem__", set)
      .def("required", [](const Outlets& self, const std::string& name) {
        return self.now().outlet_required(name);
      });
}

py::array frame_view(const morphomap::MotionSource& motion, long long f) {
  if (f < 0 || f >= static_cast<long long>(motion.frames()))
    throw py::index_error("frame " + std::to_string(f) + " is not in the motion (" +
                          std::to_string(motion.frames()) + " frames)");
  // the capsule owns the frame: a decoded frame (a big-endian file) lives as long as the view
  auto* frame = new morphomap::FrameView(motion.frame(static_cast<std::uint32_t>(f)));
  py::capsule owner(frame, [](void* p) { delete static_cast<morphomap::FrameView*>(p); });
  return view(frame->raw().data(), frame->size(), frame->dimension(), owner);
}

void bind_motion(py::module_& m) {
  py::class_<Motion>(m, "Motion")
      .def_property_readonly("frames", [](const Motion& s) { return s.now().motion().frames(); })
      .def_property_readonly("points", [](const Motion& s) { return s.now().motion().points(); })
      .def_property_readonly("dimension",
                             [](const Motion& s) { return s.now().motion().dimension(); })
      .def("frame", [](const Motion& s, long long f) { return frame_view(s.now().motion(), f); });
}

/// The memberships of every cluster, one after the other (cluster k's start at offsets[k]): the
/// Clusters' own array, viewed.
std::span<const std::uint32_t> all_points(const morphomap::Clusters& c) {
  return c.empty() ? std::span<const std::uint32_t>()
                   : std::span(c.points(0).data(), c.point_memberships());
}
std::span<const std::uint32_t> all_cells(const morphomap::Clusters& c) {
  return c.empty() ? std::span<const std::uint32_t>()
                   : std::span(c.cells(0).data(), c.cell_memberships());
}

/// offsets[k] = where cluster k's entries start in `all` (size() + 1 entries): a small copy, the
/// Clusters' offsets not being public.
template <class Of>
py::array offsets(const morphomap::Clusters& c, std::span<const std::uint32_t> all, Of of) {
  py::array_t<std::uint32_t> out(static_cast<py::ssize_t>(c.size() + 1));
  std::uint32_t* at = out.mutable_data();
  for (std::size_t k = 0; k < c.size(); ++k)
    at[k] = static_cast<std::uint32_t>((c.*of)(k).data() - all.data());
  at[c.size()] = static_cast<std::uint32_t>(all.size());
  return out;
}

void bind_clusters(py::module_& m) {
  using morphomap::Clusters;
  const auto clusters = [](const ClusterArrays& s) -> const Clusters& {
    return s.now().clusters();
  };
  py::class_<ClusterArrays>(m, "Clusters")
      .def("__len__", [clusters](const ClusterArrays& s) { return clusters(s).size(); })
      .def_property_readonly(
          "cell_dimension",
          [clusters](const ClusterArrays& s) { return clusters(s).cell_dimension(); })
      .def_property_readonly("revision",
                             [clusters](const ClusterArrays& s) { return clusters(s).revision(); })
      .def_property_readonly(
          "membership_revision",
          [clusters](const ClusterArrays& s) { return clusters(s).membership_revision(); })
      .def_property_readonly(
          "points",
          [clusters](const ClusterArrays& s) { return view(all_points(clusters(s)), s.owner); })
      .def_property_readonly(
          "cells",
          [clusters](const ClusterArrays& s) { return view(all_cells(clusters(s)), s.owner); })
      .def_property_readonly("point_offsets",
                             [clusters](const ClusterArrays& s) {
                               return offsets(clusters(s), all_points(clusters(s)),
                                              &Clusters::points);
                             })
      .def_property_readonly("cell_offsets",
                             [clusters](const ClusterArrays& s) {
                               return offsets(clusters(s), all_cells(clusters(s)),
                                              &Clusters::cells);
                             })
      .def_property_readonly("neighbours", [clusters](const ClusterArrays& s) {
        const auto pairs = clusters(s).neighbours();
        static_assert(sizeof(morphomap::ClusterPair) == 2 * sizeof(std::uint32_t));
        return view(pairs.empty() ? nullptr : &pairs.front().a, pairs.size(), 2, s.owner);
      });
}

py::array positions(const MapArrays& s) {
  Context& c = s.now();
  auto& values = c.gmap()
                     .attribute<glm::vec3>(morphomap::kVertex, morphomap::kPositionAttribute)
                     .column()
                     .values();
  const bool writable =
      (c.spec().writes & (morphomap::kStateGMap | morphomap::kStateGeometry)) != 0;
  return view(values.empty() ? nullptr : &values.front().x, values.size(), 3, s.owner, writable);
}

void bind_gmap(py::module_& m) {
  py::class_<MapArrays>(m, "GMap")
      .def_property_readonly("dimension",
                             [](const MapArrays& s) { return s.now().gmap().dimension(); })
      .def_property_readonly("capacity",
                             [](const MapArrays& s) { return s.now().gmap().capacity(); })
      .def("alpha",
           [](const MapArrays& s, unsigned i) {
             const auto& map = s.now().gmap();
             if (i > map.dimension())
               throw py::index_error("alpha_" + std::to_string(i) + " of a " +
                                     std::to_string(map.dimension()) + "-map");
             return view(map.alpha_array(i), s.owner);
           })
      .def(
          "cell_ids",
          [](const MapArrays& s, unsigned dim) {
            const auto& map = s.now().gmap();
            if (dim > map.dimension() || !map.has_cell_ids(dim))
              throw py::index_error("the map numbers no cells of dimension " + std::to_string(dim));
            return view(map.cell_id_array(dim), s.owner);
          })
      .def_property_readonly("positions", &positions);
}

morphomap::FrameClock frame_clock(const Ctx& self) {
  Context& c = self.state->now();
  if (!((c.spec().reads | c.spec().writes) & morphomap::kStateFrame))
    throw std::runtime_error(
        "reads the frame clock but its spec does not declare it: add frame to <state reads=...>");
  return c.frame();
}

void bind_context(py::module_& m) {
  py::class_<morphomap::FrameClock>(m, "FrameClock")
      .def_readonly("first", &morphomap::FrameClock::first)
      .def_readonly("last", &morphomap::FrameClock::last)
      .def_readonly("current", &morphomap::FrameClock::current)
      .def_readonly("rate", &morphomap::FrameClock::rate);
  const auto part = [](auto tag) {
    return [](py::object self) {
      decltype(tag) p;
      p.state = self.cast<const Ctx&>().state;
      p.owner = self;
      return p;
    };
  };
  py::class_<Ctx>(m, "Context")
      .def_property_readonly("instance", [](const Ctx& s) { return s.state->now().instance(); })
      .def_property_readonly("type", [](const Ctx& s) { return s.state->type; })
      .def_property_readonly("frame", &frame_clock)
      .def_property_readonly("params", part(Params{}))
      .def_property_readonly("inlets", part(Inlets{}))
      .def_property_readonly("outlets", part(Outlets{}))
      .def_property_readonly("motion",
                             [part](py::object self) {
                               self.cast<const Ctx&>()
                                   .state->now()
                                   .motion();  // refused when the spec does not read it
                               return part(Motion{})(self);
                             })
      .def_property_readonly("clusters",
                             [part](py::object self) {
                               self.cast<const Ctx&>().state->now().clusters();
                               return part(ClusterArrays{})(self);
                             })
      .def_property_readonly("gmap", [part](py::object self) {
        self.cast<const Ctx&>().state->now().gmap();
        return part(MapArrays{})(self);
      });
}

}  // namespace

py::object make_context(const std::shared_ptr<CallState>& state) {
  static py::module_* module = nullptr;  // the classes, registered once per interpreter
  if (!module) {
    module = new py::module_(py::module_::import("types").attr("ModuleType")(
        "morphomap_component", "ctx of the components written in Python (docs/python.md)"));
    bind_params(*module);
    bind_ports(*module);
    bind_motion(*module);
    bind_clusters(*module);
    bind_gmap(*module);
    bind_context(*module);
  }
  return py::cast(Ctx{state});
}

}  // namespace morphomap_python
