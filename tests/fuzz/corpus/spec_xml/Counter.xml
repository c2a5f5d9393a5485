<component name="Counter" family="sensor">
  <doc>Outputs the current frame times `scale`, and the list of frames it has seen.</doc>
  <param name="scale" type="int" default="1" min="-100" max="100" doc="multiplies the frame number"/>
  <outlet name="value" type="int" doc="frame * scale"/>
  <outlet name="seen" type="ints" doc="every frame this counter ran at"/>
  <state reads="frame"/>
</component>
