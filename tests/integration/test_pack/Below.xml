<component name="Below" family="sensor">
  <doc>Whether an integer is below a limit.</doc>
  <param name="limit" type="int" default="3" doc="the limit"/>
  <inlet name="value" type="int" doc="the integer"/>
  <outlet name="yes" type="bool" doc="value &lt; limit"/>
</component>
