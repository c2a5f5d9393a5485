<component name="ObjSequence" family="io">
  <doc>Writes the map's faces as one Wavefront OBJ per frame, OUT/PREFIX_FRAME.obj, one vertex per vertex cell (the lips of a tear are separate vertices): every 2-cell once, in cell order, as its darts run, with positions only (core.MeshSequence writes oriented faces with texture coordinates, normals, vertex colours and materials). Each file is written under a temporary name and renamed, so a file that exists is whole.</doc>
  <param name="prefix" type="string" default="frame" doc="file name prefix"/>
  <param name="up_axis" type="enum" values="z y" default="z" doc="z: the map's axes (MorphoMap, Blender and ParaView are Z-up); y: each position (x, y, z) written as (x, z, -y), for tools that read Y up"/>
  <param name="vtk_series" type="bool" default="false" doc="also write the frames as a VTK series for ParaView, OUT/PREFIX_FRAME.vtu (zlib-compressed) and OUT/PREFIX.pvd, as core.VtkSeries does"/>
  <state reads="gmap frame geometry"/>
</component>
