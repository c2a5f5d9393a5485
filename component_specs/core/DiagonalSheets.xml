<component name="DiagonalSheets" family="topological_modifier">
  <doc>An imaginary metamorphosis (the paper's section 5.5): at frame `at_frame`, every axis-aligned hexahedron whose centre (rest positions when the map has them) lies on the plane y - z = `offset` is cut in two triangular prisms by a new internal sheet through its two edges along x on that plane: the diagonals of its x- and x+ faces are inserted (split_face, once per face shared by two such hexahedra) and the volume is split by the loop of the four edges (split_volume). Outputs one dart of each new sheet (its two sides alpha_3-sewn to each other) and one dart of each volume created. Other frames: nothing. With a Unsew of alpha 3 on the sheets, the object becomes two.</doc>
  <param name="at_frame" type="int" default="0" min="0" doc="the frame of the metamorphosis"/>
  <param name="offset" type="real" default="0" doc="the cut plane is y - z = offset"/>
  <param name="cell_size" type="real" default="1" min="1e-9" doc="the hexahedra's edge length (the tolerance of the plane test)"/>
  <outlet name="faces" type="cells" doc="one dart of each new internal sheet"/>
  <outlet name="volumes" type="cells" doc="one dart of each volume created"/>
  <state reads="gmap frame" writes="gmap"/>
</component>
