<component name="PerCell" family="global_clusterer">
  <doc>Gives every cell of dimension `dimension` (faces of a 2-map, volumes of a 3-map) the one AFS point nearest to its centre (mean vertex position) at frame `frame`; ties go to the lowest point index. One cluster per point that is nearest to at least one cell, in point order, holding that point and those cells; other points are in no cluster. Writes the clusters (with their neighbour pairs) and outputs the point pairs of neighbouring clusters.</doc>
  <param name="dimension" type="int" default="-1" min="-1" max="30" doc="the dimension of the clustered cells; -1: the map's dimension"/>
  <param name="frame" type="int" default="-1" min="-1" doc="the AFS frame whose positions are matched to the cells; -1: the first frame of the run"/>
  <outlet name="neighbour_pairs" type="point_pairs" doc="point pairs (a, b) of clusters that have cells sewn to each other"/>
  <state reads="motion gmap frame" writes="clusters gmap"/>
</component>
