<component name="Unsew" family="topological_modifier">
  <doc>Unsews alpha_`alpha` at one dart of each given cell, in the order given (cells already free for alpha_`alpha` are skipped). Outputs one dart of each cell of dimension `created_dimension` that the batch created (a cell split in two keeps its id on one side; the other side is the created cell): with the defaults on a 2-map, the new vertex cells on the lips of a tear. Also outputs the darts it unsewed. With `exposed_material`, the faces a tear exposes are given their own material.</doc>
  <param name="alpha" type="int" default="2" min="0" max="30" doc="the involution to unsew (the map's dimension for a tear)"/>
  <param name="created_dimension" type="int" default="0" min="0" max="30" doc="the dimension of the created cells to output"/>
  <param name="exposed_material" type="string" default="" doc="when set, the faces on both sides of every link unsewn get this material name (the dart attribute &quot;material&quot;, which the OBJ exporter writes as usemtl): a tear's lips in a 2-map, the crack faces of a 3-map, so a renderer can shade them"/>
  <inlet name="cells" type="cells" doc="the cells to unsew"/>
  <outlet name="created" type="cells" doc="one dart of each cell the batch created"/>
  <outlet name="unsewn" type="darts" doc="the darts unsewn, one per cell"/>
  <state reads="gmap" writes="gmap"/>
</component>
