<component name="ZoneBorder" family="cell_selector">
  <doc>Turns sensed coarse point pairs into the fine cells on the border between their zones, so a tear follows the fine topology. Every cell of the clusters' dimension d is owned by one zone: the one where its weight (core.FloodZones) is largest, ties lowest zone; with `irregularity` > 0 each weight first gets irregularity times a smooth, seeded value noise of the cell's rest centre over `scale` (one noise field per zone), which makes the border — and the tear — ragged, the same for the same seed. For a pair (a, b), every zone A of a and B of b (A != B): the (d-1)-cells through which alpha_d sews a cell owned by A to a cell owned by B — in a 2-map, the edges between them. Cells already unsewn are never selected. Each cell is output once, in ascending order of its smallest dart; `dimension` must be d - 1.</doc>
  <param name="dimension" type="int" default="1" min="0" max="29" doc="the dimension of the selected cells: the clusters' cell dimension minus one"/>
  <param name="irregularity" type="real" default="0" min="0" max="1000" doc="amplitude of the ownership noise, in weight units (weights are at most 1); 0: the plain border"/>
  <param name="scale" type="real" default="0" min="0" doc="length over which the noise varies; 0: 4 times the mean rest length of an edge (on a grid, the distance between cell centres)"/>
  <param name="seed" type="int" default="1" min="0" doc="seed of the noise"/>
  <inlet name="pairs" type="point_pairs" doc="sensed point pairs"/>
  <outlet name="cells" type="cells" doc="one dart of each selected cell"/>
  <state reads="gmap clusters"/>
</component>
