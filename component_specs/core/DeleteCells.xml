<component name="DeleteCells" family="topological_modifier">
  <doc>Deletes the given cells (of the dimension the `cells` inlet carries; several darts of one cell delete it once), leaving a valid map: a d-cell touches the rest of the map only through alpha_d, so every such link is unsewn (the neighbours' cells that this disconnects split, each piece keeping the values) and the cell's darts are removed with their cells. Deleting a face of a 2-map or a volume of a 3-map leaves a hole or a cavity with a boundary; deleting a lower cell leaves the cells around it open along alpha_d. The clusters lose the cells that no longer exist (their neighbour pairs are recomputed). Outputs one dart of each cell of dimension `created_dimension` that the batch created or cut into (a new cell split off, e.g. a vertex where two faces met only through the deleted cells; or a cell that lost darts and remains, e.g. the vertices around a hole), so that UpdateClusters follows; a deletion that touches no remaining cell (a whole connected component) outputs none. Also outputs the number of cells deleted.</doc>
  <param name="created_dimension" type="int" default="0" min="0" max="30" doc="the dimension of the created cells to output"/>
  <inlet name="cells" type="cells" doc="the cells to delete"/>
  <outlet name="created" type="cells" doc="one dart of each cell the batch created or cut into"/>
  <outlet name="removed" type="int" doc="the number of distinct cells deleted"/>
  <state reads="gmap clusters" writes="gmap clusters"/>
</component>
