<component name="Simulate" family="io">
  <doc>Runs a mass-interaction scene (the model's input named by `input`, a scene JSON for morphomap simulate) and makes its result the model's motion. Put it in initial_geometry, before anything reads the motion; give the model a "frames" range within the scene's frames. With `save`, the motion is also written to OUT/motion.pc2 with its sidecar.</doc>
  <param name="input" type="string" default="scene" doc="the name of the model input holding the scene file"/>
  <param name="frames" type="int" default="0" min="0" doc="frames to simulate; 0 = the scene's own count"/>
  <param name="save" type="bool" default="false" doc="also write OUT/motion.pc2"/>
  <outlet name="breaks" type="int" doc="links that broke during the simulation"/>
  <state writes="motion"/>
</component>
