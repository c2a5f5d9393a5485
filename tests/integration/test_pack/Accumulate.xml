<component name="Accumulate" family="sensor">
  <doc>Sums the frame numbers it has seen (state a checkpoint must carry).</doc>
  <outlet name="sum" type="int" doc="sum of the frames seen so far"/>
  <outlet name="history" type="ints" doc="every frame seen so far"/>
  <state reads="frame"/>
</component>
