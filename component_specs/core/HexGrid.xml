<component name="HexGrid" family="io">
  <doc>A width x height x depth grid of cubes (a 3-map of hexahedra, 48 darts each, sewn along alpha_3 between face neighbours) with vertex positions: voxel (x, y, z) spans origin + cell_size * [x, x+1] x [y, y+1] x [z, z+1]. For an initial_geometry line.</doc>
  <param name="width" type="int" default="8" min="1" max="100000" doc="hexahedra along x"/>
  <param name="height" type="int" default="8" min="1" max="100000" doc="hexahedra along y"/>
  <param name="depth" type="int" default="8" min="1" max="100000" doc="hexahedra along z"/>
  <param name="cell_size" type="real" default="1" min="1e-9" doc="edge length of a hexahedron"/>
  <param name="origin" type="vec3" default="0 0 0" doc="the grid's minimum corner"/>
  <state writes="gmap"/>
</component>
