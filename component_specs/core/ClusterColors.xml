<component name="ClusterColors" family="io">
  <doc>Colours every face (the "color" face attribute, RGB) by the cluster that holds it, so that exported meshes show the clusters: mesh files that carry face colours (PLY, OFF; core.MeshSequence writes the attribute when it exists) and `morphomap render --color-by face|cluster`. A face takes the palette colour of the lowest-numbered cluster holding its cell of the clusters' dimension (the face itself in a 2-map, its volume in a 3-map); faces in no cluster share one colour. With by = component, or before any clustering, faces are coloured by connected component instead. The palette is the renderer's, so colours match `morphomap run --render --color-by cluster`. Put it in the export line, before the exporter.</doc>
  <param name="by" type="enum" values="cluster component" default="cluster" doc="cluster or component"/>
  <state reads="gmap clusters" writes="gmap"/>
</component>
