<component name="SplitFace" family="topological_modifier">
  <doc>Cuts faces by new edges: for each pair (d1, d2) of `pairs`, two darts of one closed face at two different vertices, a new edge joins the two vertices inside the face (in a 3-map, on both sides of a face sewn along alpha_3), in the order given. Each cut adds one edge and one face, and no vertex. Outputs one dart of each new edge (the one alpha_1-linked to d1) and one dart of each face cell the batch created.</doc>
  <inlet name="pairs" type="darts" doc="the cuts: d1, d2, d1, d2, ..."/>
  <outlet name="edges" type="cells" doc="one dart of each new edge, in the order of the cuts"/>
  <outlet name="faces" type="cells" doc="one dart of each face the batch created"/>
  <state reads="gmap" writes="gmap"/>
</component>
