<component name="QuadGrid" family="io">
  <doc>A width x height grid of quads (a 2-map) with vertex positions, in the z = 0 plane.</doc>
  <param name="width" type="int" default="32" min="1" max="100000" doc="quads along x"/>
  <param name="height" type="int" default="32" min="1" max="100000" doc="quads along y"/>
  <param name="cell_size" type="real" default="1" min="1e-9" doc="edge length of a quad"/>
  <state writes="gmap"/>
</component>
