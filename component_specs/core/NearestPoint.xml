<component name="NearestPoint" family="global_clusterer">
  <doc>One cluster per AFS point, cluster k holding point k (so a point index names its cluster): every cell of dimension `dimension` (faces of a 2-map, volumes of a 3-map) joins the cluster of the point nearest to its centre (mean vertex position) at frame `frame`; ties go to the lowest point index. Every cell is in exactly one cluster; a point nearest to no cell has a cluster with no cell. Unlike PerCell, which numbers only the clusters that receive cells, cluster indices here are point indices. Writes the clusters (with their neighbour pairs: clusters with cells sewn to each other along alpha_dimension) and outputs the point pairs of neighbouring clusters.</doc>
  <param name="dimension" type="int" default="-1" min="-1" max="30" doc="the dimension of the clustered cells; -1: the map's dimension"/>
  <param name="frame" type="int" default="-1" min="-1" doc="the AFS frame whose positions are matched to the cells; -1: the first frame of the run"/>
  <outlet name="neighbour_pairs" type="point_pairs" doc="point pairs (a, b) of clusters that have cells sewn to each other"/>
  <state reads="motion gmap frame" writes="clusters gmap"/>
</component>
