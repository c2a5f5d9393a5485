<component name="GroupFlood" family="global_clusterer">
  <doc>One cluster per named point group of the motion (a scene's "groups": the masses of one tetrahedron, one fragment), holding all the group's points, so that a cluster has enough points for a rigid fit. Cells of dimension `dimension` are shared out without overlap. mode "flood": each group seeds the free cell whose centre (mean vertex position) is nearest its centroid at frame `frame`, in the order listed; the groups then grow together ring by ring over cells sewn along alpha_dimension, a cell reached by several groups in the same ring going to the one listed first; each group's cells are thus connected, and cells of components no seed reaches are in no cluster. mode "nearest": each cell joins the group of the point nearest its centre (ties: the group listed first), which also reaches separate objects. Writes the clusters (with their neighbour pairs) and outputs the point pairs of neighbouring clusters.</doc>
  <param name="groups" type="strings" default="" doc="the group names, in order ([&quot;left&quot;, &quot;right&quot;]); empty: every group of the motion"/>
  <param name="mode" type="enum" values="flood nearest" default="flood" doc="flood (connected zones from one seed per group) or nearest (nearest point)"/>
  <param name="dimension" type="int" default="-1" min="-1" max="30" doc="the dimension of the clustered cells; -1: the map's dimension"/>
  <param name="frame" type="int" default="-1" min="-1" doc="the AFS frame whose positions are matched to the cells; -1: the first frame of the run"/>
  <outlet name="neighbour_pairs" type="point_pairs" doc="point pairs (a, b) of clusters that have cells sewn to each other"/>
  <state reads="motion gmap frame" writes="clusters gmap"/>
</component>
