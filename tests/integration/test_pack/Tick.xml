<component name="Tick" family="sensor">
  <doc>Counts its own runs within the current frame (1 at its first run of a frame).</doc>
  <outlet name="count" type="int" doc="runs so far this frame"/>
  <state reads="frame"/>
</component>
