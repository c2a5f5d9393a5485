<component name="SplitVolume" family="topological_modifier">
  <doc>Cuts volumes of a 3-map by new internal faces. `loops` holds, loop after loop (each of `loop_length` darts; 0: the whole list is one loop), one dart of the volume on each edge of a closed loop of its edges, in any order; the loop must be one simple cycle that separates the volume's boundary in two. A new face bounded by the loop is inserted, its two sides sewn to each other along alpha_3 and along alpha_2 to the faces on either side, so the volume becomes two (the new volume gets a copy of the old one's attributes, its cluster origin included). Each cut adds one face and one volume, no edge and no vertex. Outputs one dart of each new face and one dart of each volume cell the batch created.</doc>
  <param name="loop_length" type="int" default="0" min="0" max="1000000" doc="darts per loop; 0: one loop"/>
  <inlet name="loops" type="darts" doc="the loops, one dart per edge"/>
  <outlet name="faces" type="cells" doc="one dart of each new internal face"/>
  <outlet name="volumes" type="cells" doc="one dart of each volume the batch created"/>
  <state reads="gmap" writes="gmap"/>
</component>
