<component name="PartPieces" family="animator">
  <doc>Moves the connected pieces of the map apart, on top of the animator before it in the animation line (which wrote this frame's positions): from frame `from_frame` (by default the first frame the map is in several pieces), each piece moves along the direction from the centroid of all vertices to its own centroid (both of this frame's positions), by `distance` times a smoothstep of the time since `from_frame` over `frames` frames, and by `distance` afterwards. The speed is zero at both ends, so the pieces ease apart and settle while they go on following their own motion. A map in one piece does not move. Meant for imaginary metamorphoses (the paper's section 5.5, examples/imaginary_box): the points of the motion know nothing of the split, and the pieces part anyway. Its pieces are found again only when the topology changed.</doc>
  <param name="from_frame" type="int" default="-1" min="-1" doc="the frame the parting starts; -1: the first frame the map is in two pieces or more (the metamorphosis' frame, whichever it is)"/>
  <param name="frames" type="int" default="12" min="1" doc="how many frames the parting takes"/>
  <param name="distance" type="real" default="0.1" min="0" doc="how far each piece ends up from where its motion puts it, in units of length"/>
  <state reads="gmap frame" writes="geometry"/>
</component>
