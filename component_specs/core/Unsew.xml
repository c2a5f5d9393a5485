<component name="Unsew" family="topological_modifier">
  <doc>Unsews alpha_`alpha` at one dart of each given cell, in the order given (cells already free for alpha_`alpha` are skipped). Outputs one dart of each cell of dimension `created_dimension` that the batch created (a cell split in two keeps its id on one side; the other side is the created cell): with the defaults on a 2-map, the new vertex cells on the lips of a tear. Also outputs the darts it unsewed.</doc>
  <param name="alpha" type="int" default="2" min="0" max="30" doc="the involution to unsew (the map's dimension for a tear)"/>
  <param name="created_dimension" type="int" default="0" min="0" max="30" doc="the dimension of the created cells to output"/>
  <inlet name="cells" type="cells" doc="the cells to unsew"/>
  <outlet name="created" type="cells" doc="one dart of each cell the batch created"/>
  <outlet name="unsewn" type="darts" doc="the darts unsewn, one per cell"/>
  <state reads="gmap" writes="gmap"/>
</component>
