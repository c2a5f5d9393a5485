#pragma once
// Port values: what flows from an outlet to the inlets wired to it. Every port type has a stable
// name, and connections are checked by that name when a model loads: "point_pairs" connects to
// "point_pairs" and nothing else. There is no implicit conversion between port types.
//
// Built-in types (name: C++ type):
//   bool: bool            int: std::int64_t      real: double        string: std::string
//   vec3: glm::vec3        ints: Ints              reals: Reals        point_pairs: PointPairs
//   darts: Darts           cells: Cells (darts, one per cell, and the cells' dimension)
// A pack adds its own with MORPHOMAP_PORT_TYPE(CppType, "pack.name").

#include <any>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/topology/dart.hpp"

namespace morphomap {

/// Two AFS point indices (a sensed pair, a candidate pair).
struct PointPair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  friend bool operator==(const PointPair&, const PointPair&) = default;
};

using Ints = std::vector<std::int64_t>;
using Reals = std::vector<double>;
using PointPairs = std::vector<PointPair>;
using Darts = std::vector<Dart>;

/// Cells given by one dart each, all of one dimension.
struct Cells {
  unsigned dimension = 0;
  Darts darts;
};

/// The stable name of a port type; specialised for every type that may travel on a port.
template <class T>
struct PortType;

#define MORPHOMAP_PORT_TYPE(CppType, Name)                \
  template <>                                             \
  struct morphomap::PortType<CppType> {                   \
    static constexpr const char* name = Name;             \
  };

}  // namespace morphomap

MORPHOMAP_PORT_TYPE(bool, "bool")
MORPHOMAP_PORT_TYPE(std::int64_t, "int")
MORPHOMAP_PORT_TYPE(double, "real")
MORPHOMAP_PORT_TYPE(std::string, "string")
MORPHOMAP_PORT_TYPE(glm::vec3, "vec3")
MORPHOMAP_PORT_TYPE(morphomap::Ints, "ints")
MORPHOMAP_PORT_TYPE(morphomap::Reals, "reals")
MORPHOMAP_PORT_TYPE(morphomap::PointPairs, "point_pairs")
MORPHOMAP_PORT_TYPE(morphomap::Darts, "darts")
MORPHOMAP_PORT_TYPE(morphomap::Cells, "cells")

namespace morphomap {

/// The names of the built-in port types, for checking specs.
const std::vector<std::string>& builtin_port_types();

/// One outlet's value. It keeps its value until its component runs again.
struct PortSlot {
  std::string type;  // the port type name
  std::any value;    // holds the C++ type of `type`, default-constructed until first written

  template <class T>
  static PortSlot make() {
    return PortSlot{PortType<T>::name, std::any(T{})};
  }
};

}  // namespace morphomap
