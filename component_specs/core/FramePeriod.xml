<component name="FramePeriod" family="sensor">
  <doc>True on every `period`-th frame of the run (the first frame, first + period, ...) and on the last one: a condition for an "if" block, to export a heavy map only now and then.</doc>
  <param name="period" type="int" default="1" min="1" doc="frames between two true frames"/>
  <outlet name="now" type="bool" doc="this frame is one of them"/>
  <state reads="frame"/>
</component>
