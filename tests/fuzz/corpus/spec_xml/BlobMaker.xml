<component name="BlobMaker" family="sensor">
  <doc>Puts a value of the pack's own type on its outlet.</doc>
  <param name="text" type="string" default="hello" doc="what the blob says"/>
  <outlet name="blob" type="testpack.blob" cpp="testpack::Blob" include="blob.hpp" doc="a blob"/>
  <state reads="frame"/>
</component>
