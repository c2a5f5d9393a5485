<component name="Thrower" family="io">
  <doc>Throws a std::runtime_error at frame `at`.</doc>
  <param name="at" type="int" default="2" doc="the frame that fails"/>
  <state reads="frame"/>
</component>
