<component name="UpdateZones" family="local_clusterer">
  <doc>Keeps zones (core.FloodZones, or any clusters) consistent after a topological modification, whenever `created` holds cells: new cells of the clusters' dimension join the clusters of the cell they came from (with its weight); then every zone keeps only the cells it can still reach from its seed — its cell of largest weight, ties lowest id — through its own cells sewn along alpha_d, the others leave it (their weights are kept otherwise); then the neighbour pairs are recomputed. Once a tear separates two zones, neither keeps cells on the other's side, so animators that follow the clusters of a vertex's incident cells stop interpolating across it. Outputs the memberships dropped.</doc>
  <inlet name="created" type="cells" doc="the cells created by the modification (any dimension): the signal that the map changed"/>
  <outlet name="dropped" type="int" doc="zone memberships dropped by this run"/>
  <state reads="gmap clusters" writes="clusters gmap"/>
</component>
