<component name="FloodZones" family="global_clusterer">
  <doc>Overlapping, weighted zones that tie a few AFS points to many cells, from any point layout (quad centres, mesh vertices, scattered particles). One zone per point: its seed is the live cell of dimension `dimension` whose centre is nearest the point at frame `frame` (ties: lowest cell id); the zone grows best first through cells sewn along alpha_dimension, nearest the point first (falloff geometric) or ring by ring from the seed (topological), ties by lowest cell id, until it holds `zone_size` cells and every cell tied with the last. A cell at distance (or ring) t weighs (1 - (t/R)^2)^2, R the distance of the first cell left out, so weights fall smoothly to 0 at the rim. Cells no zone reached then join, breadth first, the zone of the covered cell that reaches them first (that zone's R becoming 1.25 times its largest distance), so every cell of a component holding a seed is in a zone. With zone_size 0 the size is `overlap` times cells per point: each cell lies in about `overlap` zones. Writes the clusters with their weights and neighbour pairs; outputs the point pairs of neighbouring zones and the zone size used. See docs/design/0009-resolution-decoupling.md.</doc>
  <param name="zone_size" type="int" default="0" min="0" max="100000000" doc="cells per zone; 0: overlap times cells per point"/>
  <param name="overlap" type="real" default="4" min="1" max="1000" doc="with zone_size 0: about how many zones hold each cell"/>
  <param name="falloff" type="enum" values="geometric topological" default="geometric" doc="geometric (distance to the point) or topological (rings of cells from the seed)"/>
  <param name="dimension" type="int" default="-1" min="-1" max="30" doc="the dimension of the clustered cells; -1: the map's dimension"/>
  <param name="frame" type="int" default="-1" min="-1" doc="the AFS frame whose positions seed the zones; -1: the first frame of the run"/>
  <outlet name="neighbour_pairs" type="point_pairs" doc="point pairs of zones that share or sew cells"/>
  <outlet name="zone_size" type="int" doc="the zone size used"/>
  <state reads="motion gmap frame" writes="clusters gmap"/>
</component>
