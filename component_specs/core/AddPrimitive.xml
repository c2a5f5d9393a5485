<component name="AddPrimitive" family="io">
  <doc>Adds a closed primitive to the map as a new connected component (or starts the map with it), so that several objects share one map and one motion: put one AddPrimitive per object in initial_geometry, before anything puts attributes on the map (appending renumbers the cells and keeps only vertex positions). The shape: with vertex positions, as a surface (`volume` false: a 2-map of its boundary, every edge on two faces) or as a volume (a 3-map). box: an axis-aligned box from `origin` (its minimum corner) of `size`, cut into cells_x x cells_y x cells_z quads or hexahedra. bar: a box of `length` along +x from `origin`, square cross-section of side `thickness` centred on the x axis through `origin`, `segments` along the length, `cross_subdivisions` across each side. torus: around the z axis through `origin`, radii `major_radius` and `minor_radius`, `segments` x `minor_segments` quads (surface) or `segments` slices of cross_subdivisions^2 hexahedra over a square cross-section (volume). cone: base disc of `radius` centred on `origin` (normal -z), apex `cone_height` above it, `segments` around the axis and `rings` bands (volume: triangular prisms and tetrahedra). Euler characteristic: box, bar, cone surfaces 2, torus surface 0; box, bar, cone volumes 1, torus volume 0. The map and the shape must have the same dimension.</doc>
  <param name="shape" type="enum" values="box bar torus cone" default="box" doc="box, bar, torus or cone"/>
  <param name="volume" type="bool" default="false" doc="a 3-map of the solid instead of a 2-map of its surface"/>
  <param name="origin" type="vec3" default="0 0 0" doc="box: minimum corner; bar: centre of its start; torus: centre; cone: centre of the base"/>
  <param name="size" type="vec3" default="1 1 1" doc="box: the extent along x, y, z"/>
  <param name="cells_x" type="int" default="1" min="1" max="100000" doc="box: quads or hexahedra along x"/>
  <param name="cells_y" type="int" default="1" min="1" max="100000" doc="box: quads or hexahedra along y"/>
  <param name="cells_z" type="int" default="1" min="1" max="100000" doc="box: quads or hexahedra along z"/>
  <param name="length" type="real" default="4" min="1e-9" doc="bar: length along x"/>
  <param name="thickness" type="real" default="0.5" min="1e-9" doc="bar: side of the square cross-section"/>
  <param name="segments" type="int" default="0" min="0" max="100000" doc="subdivisions along the bar (default 8), around the torus (24) or around the cone (16); 0: that default"/>
  <param name="cross_subdivisions" type="int" default="1" min="1" max="10000" doc="bar: subdivisions across each side; torus volume: across the square cross-section"/>
  <param name="major_radius" type="real" default="1" min="1e-9" doc="torus: distance from the axis to the tube's centre"/>
  <param name="minor_radius" type="real" default="0.25" min="1e-9" doc="torus: radius of the tube (below major_radius)"/>
  <param name="minor_segments" type="int" default="0" min="0" max="100000" doc="torus surface: quads around the tube (default 12); 0: that default"/>
  <param name="radius" type="real" default="0.5" min="1e-9" doc="cone: radius of the base"/>
  <param name="cone_height" type="real" default="1" min="1e-9" doc="cone: apex height above the base"/>
  <param name="rings" type="int" default="1" min="1" max="10000" doc="cone: bands up the side"/>
  <state writes="gmap"/>
</component>
