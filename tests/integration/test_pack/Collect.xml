<component name="Collect" family="io">
  <doc>Appends each integer it reads to a list (and counts its runs).</doc>
  <inlet name="value" type="int" doc="what to append" optional="true"/>
  <outlet name="all" type="ints" doc="everything appended so far"/>
</component>
