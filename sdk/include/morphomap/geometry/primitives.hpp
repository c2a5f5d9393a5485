#pragma once
// Closed primitives with vertex positions, each as a surface (a 2-map of its boundary, no
// alpha_2-free dart) and as a volume (a 3-map). The surfaces go through make_surface_from_polygons
// and the curved volumes through make_volume_from_polyhedra, so they obey the same rules as
// imported meshes; the *_polygons / *_polyhedra functions give the soups themselves.
//
// Euler characteristics (V - E + F for surfaces, V - E + F - C for volumes): box, bar and cone
// surfaces 2, torus surface 0; box, bar and cone volumes 1 (a ball), torus volume 0.

#include <glm/vec3.hpp>

#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/geometry/polyhedron_soup.hpp"
#include "morphomap/topology/gmap.hpp"

namespace morphomap {

/// An axis-aligned box from `origin` (its minimum corner) with `size`, split into
/// width x height x depth quads (surface) or hexahedra (volume) along x, y, z.
struct BoxOptions {
  unsigned width = 1, height = 1, depth = 1;
  glm::vec3 size{1.0f};
  glm::vec3 origin{0.0f};
};
PolygonSoup box_polygons(const BoxOptions& options);
GMap make_box_surface(const BoxOptions& options);
/// A hexahedral grid (make_hex_grid) over the box.
GMap make_box_volume(const BoxOptions& options);

/// A long box along +x from `origin`, with a square cross-section of side `thickness` centred on
/// the x axis through `origin`: `segments` subdivisions along the length, `cross_subdivisions`
/// across each side.
struct BarOptions {
  float length = 4.0f;
  float thickness = 0.5f;
  unsigned segments = 8;
  unsigned cross_subdivisions = 1;
  glm::vec3 origin{0.0f};
};
BoxOptions bar_box(const BarOptions& options);
GMap make_bar_surface(const BarOptions& options);
GMap make_bar_volume(const BarOptions& options);

/// A torus around the z axis through `center`. Surface: major x minor quads on a circular tube of
/// radius minor_radius, periodic in both directions. Volume: a ring of major_segments slices,
/// each cross_subdivisions^2 hexahedra over a square cross-section of side 2 minor_radius.
struct TorusOptions {
  float major_radius = 1.0f;
  float minor_radius = 0.25f;
  unsigned major_segments = 24;
  unsigned minor_segments = 12;
  unsigned cross_subdivisions = 1;
  glm::vec3 center{0.0f};
};
PolygonSoup torus_polygons(const TorusOptions& options);
PolyhedronSoup torus_polyhedra(const TorusOptions& options);
GMap make_torus_surface(const TorusOptions& options);
GMap make_torus_volume(const TorusOptions& options);

/// A cone with its base disc at `base_center` (normal -z) and its apex `height` above it.
/// Surface: `rings` bands up the side (quads, then a fan of triangles to the apex), closed by a
/// fan of triangles around the base centre. Volume: the same faceted solid cut into `segments`
/// wedges around the axis, each band a triangular prism and the top band a tetrahedron, i.e. an
/// inscribed polyhedral approximation of the cone (no hexahedra meet the axis).
struct ConeOptions {
  float radius = 0.5f;
  float height = 1.0f;
  unsigned segments = 16;
  unsigned rings = 1;
  glm::vec3 base_center{0.0f};
};
PolygonSoup cone_polygons(const ConeOptions& options);
PolyhedronSoup cone_polyhedra(const ConeOptions& options);
GMap make_cone_surface(const ConeOptions& options);
GMap make_cone_volume(const ConeOptions& options);

}  // namespace morphomap
