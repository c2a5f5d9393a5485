<component name="RigidPerCluster" family="animator">
  <doc>Moves every cluster as a solid: per cluster, the rotation and translation that best carry its AFS points from frame `rest_frame` to the current frame (least squares, Horn's closed form with unit quaternions), applied to the rest positions of the vertices of its cells. A vertex that belongs to cells of several clusters takes the mean of their motions, each cluster counted once; after an unsew separates two fragments, each side's vertices see only their own cluster, so each fragment moves rigidly with its points. A cluster of one point only translates; a vertex in no cluster stays at rest. Rest positions are taken at the first run into the vertex attribute "rest_position".</doc>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame of the rest shape; -1: the first frame of the run"/>
  <state reads="motion gmap clusters frame" writes="geometry gmap"/>
</component>
