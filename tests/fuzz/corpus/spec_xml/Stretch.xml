<component name="Stretch" family="sensor">
  <doc>Point pairs that have stayed stretched past a threshold for `frames` consecutive frames: a pair fires at frame f when its stretch is over the threshold in each of the motion frames f - frames + 1 .. f (sustained stretch), so a spike that lasts fewer frames never fires; before the motion has that many frames nothing fires. The stretch is the pair's distance divided by its distance at frame `rest_frame` (relative, the default) or the distance itself. Candidates are the pairs on the `candidates` inlet when it holds any, otherwise the point pairs of neighbouring clusters, as core.PairDistance. Also outputs the largest stretch over all candidates at the current frame. With frames = 1 it senses what core.PairDistance senses.</doc>
  <param name="threshold" type="real" default="1.5" min="0" max="1e30" doc="ratio to the rest distance (relative) or a distance"/>
  <param name="frames" type="int" default="3" min="1" max="100000" doc="k: the number of consecutive motion frames the stretch must hold"/>
  <param name="relative" type="bool" default="true" doc="compare to the rest distance rather than to an absolute length"/>
  <param name="rest_frame" type="int" default="-1" min="-1" doc="the AFS frame of the rest distances; -1: the first frame of the run"/>
  <inlet name="candidates" type="point_pairs" optional="true" doc="explicit pairs to watch; empty: cluster neighbours"/>
  <outlet name="pairs" type="point_pairs" doc="candidate pairs over the threshold in each of the last k frames"/>
  <outlet name="max_stretch" type="real" doc="largest stretch among the candidates this frame"/>
  <state reads="motion clusters frame"/>
</component>
