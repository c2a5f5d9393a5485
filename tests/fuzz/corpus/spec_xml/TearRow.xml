<component name="TearRow" family="topological_modifier">
  <doc>Unsews alpha_2 along the row of edges between quad rows `row` and `row` + 1 of a grid built by core.QuadGrid, from x = 0, `edges_per_frame` edges a frame from `start_frame` on.</doc>
  <param name="row" type="int" default="0" min="0" doc="the tear runs between quad rows row and row + 1"/>
  <param name="grid_width" type="int" default="32" min="1" doc="width of the grid, in quads"/>
  <param name="start_frame" type="int" default="0" doc="first frame that tears"/>
  <param name="edges_per_frame" type="int" default="1" min="0" doc="edges torn each frame"/>
  <outlet name="torn" type="darts" doc="one dart of each edge torn this frame"/>
  <state reads="gmap frame" writes="gmap"/>
</component>
