<component name="Stopwatch" family="io">
  <doc>Outputs the steady clock (seconds) when it runs: placed between the components of a line, it lets a benchmark time each of them through the real engine.</doc>
  <outlet name="seconds" type="real" doc="steady clock time of this run, in seconds"/>
</component>
