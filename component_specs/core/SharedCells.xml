<component name="SharedCells" family="cell_selector">
  <doc>The cells shared by the two clusters of each sensed point pair: for a pair (a, b), every cluster A of point a and B of point b (A != B), the (d-1)-cells through which alpha_d sews a cell of A to a cell of B, d being the clusters' cell dimension — in a 2-map clustered by faces, the edges between a face of A and a face of B; in a 3-map clustered by volumes, the faces between them. Cells already unsewn are not shared any more and never selected. Each cell is output once, in ascending order of its smallest dart; `dimension` must be d - 1.</doc>
  <param name="dimension" type="int" default="1" min="0" max="29" doc="the dimension of the selected cells: the clusters' cell dimension minus one"/>
  <inlet name="pairs" type="point_pairs" doc="sensed point pairs"/>
  <outlet name="cells" type="cells" doc="one dart of each selected cell"/>
  <state reads="gmap clusters"/>
</component>
