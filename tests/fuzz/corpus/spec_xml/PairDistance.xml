<component name="PairDistance" family="sensor">
  <doc>Point pairs that have stretched past a threshold this frame. Candidates are the pairs on the `candidates` inlet when it holds any, otherwise the point pairs of neighbouring clusters (clusters with cells sewn to each other, kept up to date by the local clusterer). With `relative`, a pair is sensed when its distance exceeds `threshold` times its distance at frame `rest_frame`; otherwise when its distance exceeds `threshold` (length units). Also outputs the largest ratio (or distance) over all candidates.</doc>
  <param name="threshold" type="real" default="1.5" min="0" max="1e30" doc="ratio to the rest distance (relative) or a distance"/>
  <param name="relative" type="bool" default="true" doc="compare to the rest distance rather than to an absolute length"/>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame of the rest distances; -1: the first frame of the run"/>
  <inlet name="candidates" type="point_pairs" optional="true" doc="explicit pairs to watch; empty: cluster neighbours"/>
  <outlet name="pairs" type="point_pairs" doc="candidate pairs over the threshold this frame"/>
  <outlet name="max_stretch" type="real" doc="largest ratio (relative) or distance among the candidates this frame"/>
  <state reads="motion clusters frame"/>
</component>
