<component name="UpdateClusters" family="local_clusterer">
  <doc>Keeps the clusters consistent after a topological modification, whenever `created` holds cells: every new cell of the clusters' dimension (one that a split made, in no cluster yet) joins the clusters of the cell it came from, then the neighbour pairs are recomputed from the map, so that two clusters whose cells are no longer sewn to each other stop being candidates. Outputs the candidate point pairs that still hold: the `candidates` inlet filtered to pairs whose points have neighbouring clusters, or, unwired, the point pairs of all neighbouring clusters.</doc>
  <inlet name="created" type="cells" doc="the cells created by the modification (any dimension): the signal that the map changed"/>
  <inlet name="candidates" type="point_pairs" optional="true" doc="explicit candidate pairs to filter"/>
  <outlet name="candidates_left" type="point_pairs" doc="the candidate pairs that still share cells"/>
  <outlet name="dropped" type="int" doc="candidate pairs dropped by this run"/>
  <state reads="gmap clusters" writes="clusters"/>
</component>
