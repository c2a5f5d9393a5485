<component name="Sleep" family="io">
  <doc>Sleeps `ms` milliseconds per run, so that a test can kill a run between checkpoints.</doc>
  <param name="ms" type="int" default="10" min="0" max="10000" doc="milliseconds per run"/>
</component>
