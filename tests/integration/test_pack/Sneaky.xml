<component name="Sneaky" family="io">
  <doc>Touches the G-map without declaring it: the SDK must refuse.</doc>
</component>
