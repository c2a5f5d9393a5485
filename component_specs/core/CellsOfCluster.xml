<component name="CellsOfCluster" family="cell_selector">
  <doc>The cells of dimension `dimension` of the clusters named on `clusters` (cluster indices) and, when `cluster` is at least 0, of that cluster too. With `dimension` the clusters' own (the default), the clusters' cells themselves; with another, every cell of that dimension incident to one of them (the edges of a cluster of faces, the faces of a cluster of volumes, ...). Each cell is output once, by its smallest dart lying in a named cluster's cell, in ascending dart order. With NearestPoint, a cluster index is a point index. A named cluster that does not exist is an error; no cluster named outputs no cell.</doc>
  <param name="cluster" type="int" default="-1" min="-1" doc="a cluster to select besides those on the inlet; -1: none"/>
  <param name="dimension" type="int" default="-1" min="-1" max="30" doc="the dimension of the output cells; -1: the clusters' cell dimension"/>
  <inlet name="clusters" type="ints" optional="true" doc="indices of the clusters whose cells are selected"/>
  <outlet name="cells" type="cells" doc="one dart of each selected cell"/>
  <state reads="gmap clusters" writes="gmap"/>
</component>
