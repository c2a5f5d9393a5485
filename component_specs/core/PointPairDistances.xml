<component name="PointPairDistances" family="sensor">
  <doc>Distances of point pairs given explicitly, each over a threshold: the pairs on the `watched` inlet when it holds any, otherwise the `pairs` parameter (AFS point indices, [[a, b], [c, d], ...]). The distance is compared as in core.PairDistance: divided by the pair's distance at frame `rest_frame` (relative) or as a length. With `mode` set, every pair is sensed on its own: it fires at each frame its distance is over the threshold. With `mode` sequence, the list is ordered: pair i can fire only once pairs 0 .. i-1 have all fired (at this frame or an earlier one), so a tear scripted along a path opens in that order even when a later pair stretches first; a pair that has fired goes on firing whenever it is over the threshold, as in a set. A new list (different pairs on the inlet) starts afresh. Outputs the pairs that fire this frame in list order, how many pairs of the list have fired so far, and the largest distance value.</doc>
  <param name="pairs" type="pairs" default="" min="0" doc="the pairs when the watched inlet is empty: [[a, b], [c, d], ...]"/>
  <param name="mode" type="enum" values="set sequence" default="set" doc="set: each pair on its own; sequence: pair i + 1 fires only after pair i has"/>
  <param name="threshold" type="real" default="1.5" min="0" max="1e30" doc="ratio to the rest distance (relative) or a distance"/>
  <param name="relative" type="bool" default="true" doc="compare to the rest distance rather than to an absolute length"/>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame of the rest distances; -1: the first frame of the run"/>
  <inlet name="watched" type="point_pairs" optional="true" doc="the pairs, in order; empty: the pairs parameter"/>
  <outlet name="fired" type="point_pairs" doc="the pairs that fire this frame, in list order"/>
  <outlet name="reached" type="int" doc="how many pairs of the list have fired so far"/>
  <outlet name="max_stretch" type="real" doc="largest ratio (relative) or distance among the pairs this frame"/>
  <state reads="motion frame"/>
</component>
