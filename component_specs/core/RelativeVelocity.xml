<component name="RelativeVelocity" family="sensor">
  <doc>Point pairs moving relative to each other faster than a threshold this frame. The velocity of a pair is taken from the AFS positions of the motion frame before the current one and of the current frame, in length units per second of the motion (its frame rate), so a run that skips frames still compares consecutive motion frames; at motion frame 0 nothing fires. With `measure` separation (the default) the speed is the rate at which the pair's distance grows (negative when the points close in, so only pairs moving apart fire); with magnitude it is the length of the relative velocity vector (a pair turning rigidly fires too). With `relative`, the speed is divided by the pair's distance at the previous frame (a strain rate, per second). A rigidly translated pair has a relative velocity of zero under both measures. Candidates are the pairs on the `candidates` inlet when it holds any, otherwise the point pairs of neighbouring clusters, as core.PairDistance. Also outputs the largest value over all candidates.</doc>
  <param name="threshold" type="real" default="1.0" min="0" max="1e30" doc="a speed (length units per second) or, with relative, a strain rate (per second)"/>
  <param name="measure" type="enum" values="separation magnitude" default="separation" doc="separation: the rate of change of the pair's distance; magnitude: the length of the relative velocity"/>
  <param name="relative" type="bool" default="false" doc="divide the speed by the pair's distance at the previous frame"/>
  <inlet name="candidates" type="point_pairs" optional="true" doc="explicit pairs to watch; empty: cluster neighbours"/>
  <outlet name="pairs" type="point_pairs" doc="candidate pairs faster than the threshold this frame"/>
  <outlet name="max_speed" type="real" doc="largest speed (or strain rate) among the candidates this frame"/>
  <state reads="motion clusters frame"/>
</component>
