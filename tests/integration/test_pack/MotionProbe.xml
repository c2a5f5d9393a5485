<component name="MotionProbe" family="sensor">
  <doc>Reads the motion: its number of points and the x of point 0 at the current frame.</doc>
  <outlet name="points" type="int" doc="points of the motion"/>
  <outlet name="x0" type="real" doc="x of point 0 now"/>
  <state reads="motion frame"/>
</component>
