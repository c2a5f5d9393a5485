<component name="Hoarder" family="sensor">
  <doc>Keeps a count between frames without saying how to checkpoint it.</doc>
  <state reads="frame"/>
</component>
