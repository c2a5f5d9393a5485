<component name="BlobReader" family="sensor">
  <doc>Reads the pack's own type from its inlet.</doc>
  <inlet name="blob" type="testpack.blob" cpp="testpack::Blob" include="blob.hpp" doc="a blob"/>
  <outlet name="length" type="int" doc="length of the blob's text plus its frame"/>
</component>
