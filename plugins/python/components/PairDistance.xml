<component name="PairDistance" family="sensor">
  <doc>core.PairDistance written in Python with NumPy (PairDistance.py beside this spec): the same parameters, ports and results, byte for byte. Candidates are the pairs on `candidates` when it holds any, else the point pairs of neighbouring clusters; a pair is sensed when its distance is over `threshold` times its distance at `rest_frame` (relative) or over `threshold`. Also outputs the largest ratio (or distance).</doc>
  <param name="threshold" type="real" default="1.5" min="0" max="1e30" doc="ratio to the rest distance (relative) or a distance"/>
  <param name="relative" type="bool" default="true" doc="compare to the rest distance rather than to an absolute length"/>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame of the rest distances; -1: the first frame of the run"/>
  <inlet name="candidates" type="point_pairs" optional="true" doc="explicit pairs to watch; empty: cluster neighbours"/>
  <outlet name="pairs" type="point_pairs" doc="candidate pairs over the threshold this frame"/>
  <outlet name="max_stretch" type="real" doc="largest ratio (relative) or distance among the candidates this frame"/>
  <state reads="motion clusters frame"/>
</component>
