#pragma once
// The shape parameters that Primitive and AddPrimitive share (shape, volume, origin, size,
// cells_x/y/z, length, thickness, segments, cross_subdivisions, major_radius, minor_radius,
// minor_segments, radius, cone_height, rings), read in one place so that both components build
// the same map from the same parameters and refuse bad ones with the same words.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "morphomap/component/component.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/primitives.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// The name of a primitive's shape: `Shape` is a component's generated enum of the parameter
/// `shape` (values box, bar, torus, cone; each component has its own).
template <class Shape>
std::string primitive_shape_name(Shape shape) {
  switch (shape) {
    case Shape::box:
      return "box";
    case Shape::bar:
      return "bar";
    case Shape::torus:
      return "torus";
    case Shape::cone:
      return "cone";
  }
  return "?";
}

/// The primitive `param` names: a 3-map of the solid when param.volume, else a 2-map of its
/// surface. `Params` is a generated component's parameter struct with the fields above (a template
/// because each component has its own struct; `shape` its enum box, bar, torus, cone). Throws
/// ComponentError on options the builders refuse.
template <class Params>
GMap make_primitive_shape(const Params& param) {
  // 0 for a count means the builder's own default
  const auto count = [](std::int64_t value, unsigned shape_default) {
    return value > 0 ? static_cast<unsigned>(value) : shape_default;
  };
  const bool volume = param.volume;
  using Shape = decltype(param.shape);
  const Shape shape = param.shape;
  try {
    if (shape == Shape::box) {
      BoxOptions box;
      box.width = static_cast<unsigned>(param.cells_x);
      box.height = static_cast<unsigned>(param.cells_y);
      box.depth = static_cast<unsigned>(param.cells_z);
      box.size = param.size;
      box.origin = param.origin;
      return volume ? make_box_volume(box) : make_box_surface(box);
    }
    if (shape == Shape::bar) {
      BarOptions bar;
      bar.length = static_cast<float>(param.length);
      bar.thickness = static_cast<float>(param.thickness);
      bar.segments = count(param.segments, bar.segments);
      bar.cross_subdivisions = static_cast<unsigned>(param.cross_subdivisions);
      bar.origin = param.origin;
      return volume ? make_bar_volume(bar) : make_bar_surface(bar);
    }
    if (shape == Shape::torus) {
      TorusOptions torus;
      torus.major_radius = static_cast<float>(param.major_radius);
      torus.minor_radius = static_cast<float>(param.minor_radius);
      torus.major_segments = count(param.segments, torus.major_segments);
      torus.minor_segments = count(param.minor_segments, torus.minor_segments);
      torus.cross_subdivisions = static_cast<unsigned>(param.cross_subdivisions);
      torus.center = param.origin;
      return volume ? make_torus_volume(torus) : make_torus_surface(torus);
    }
    if (shape == Shape::cone) {
      ConeOptions cone;
      cone.radius = static_cast<float>(param.radius);
      cone.height = static_cast<float>(param.cone_height);
      cone.segments = count(param.segments, cone.segments);
      cone.rings = static_cast<unsigned>(param.rings);
      cone.base_center = param.origin;
      return volume ? make_cone_volume(cone) : make_cone_surface(cone);
    }
  } catch (const std::invalid_argument& e) {
    throw ComponentError(std::string(e.what()) + " (shape " + primitive_shape_name(shape) + ")");
  } catch (const MeshImportError& e) {
    throw ComponentError(e.what());
  }
  throw ComponentError("shape " + std::to_string(static_cast<int>(shape)) +
                       ": not one of box, bar, torus, cone");  // the spec lists only these
}

}  // namespace morphomap
