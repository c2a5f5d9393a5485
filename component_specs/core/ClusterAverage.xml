<component name="ClusterAverage" family="animator">
  <doc>The paper's animator (section 5.1): every vertex cell moves from its rest position by the mean displacement, since frame `rest_frame`, of the AFS points of the clusters of the cells (of the clusters' dimension) incident to it, each point counted once. A vertex that an unsew split sees only the cells still around it, so the two lips of a tear follow their own sides. A vertex with no clustered cell around it stays at rest. Rest positions are taken at the first run, into the vertex attribute "rest_position", which an unsew copies to the new vertex cells.</doc>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame displacements are measured from; -1: the first frame of the run"/>
  <state reads="motion gmap clusters frame" writes="geometry gmap"/>
</component>
