<component name="Sew" family="topological_modifier">
  <doc>Sews alpha_`alpha` pairs of darts, in order: the pairs (d, e) of the `darts` inlet (d0 e0 d1 e1 ...) then those of `pairs`, each sewn over the whole orbit the kernel matches (GMap::sew: the cells it joins merge, values by each attribute's merge policy). A sew the kernel refuses (a dart already sewn, orbits that do not match, ...) is reported with the kernel's reason (why_not_sewable): with on_refused=error the whole batch is refused before the map is touched; with skip the others are sewn and `refused` counts the rest. Clusters follow: a cell of their dimension merged into another passes its clusters to it. Outputs one dart of each cell of dimension `created_dimension` holding a sewn dart (the cells the sews joined: on the defaults of a 2-map, the edges closed again), so UpdateClusters can follow, and the darts d sewn.</doc>
  <param name="alpha" type="int" default="2" min="0" max="30" doc="the involution to sew"/>
  <param name="created_dimension" type="int" default="1" min="0" max="30" doc="the dimension of the joined cells to output"/>
  <param name="pairs" type="string" default="" doc="more pairs, as dart indices separated by spaces: d0 e0 d1 e1 ..."/>
  <param name="on_refused" type="string" default="error" doc="error: a refused sew fails the batch, untouched; skip: sew the others"/>
  <inlet name="darts" type="darts" optional="true" doc="pairs of darts to sew: d0 e0 d1 e1 ..."/>
  <outlet name="created" type="cells" doc="one dart of each cell the sews joined"/>
  <outlet name="sewn" type="darts" doc="the first dart d of each pair sewn"/>
  <outlet name="refused" type="int" doc="pairs refused (skip mode)"/>
  <outlet name="first_refusal" type="string" doc="the kernel's reason for the first pair refused, or empty"/>
  <state reads="gmap clusters" writes="gmap clusters"/>
</component>
