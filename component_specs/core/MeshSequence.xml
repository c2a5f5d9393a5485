<component name="MeshSequence" family="io">
  <doc>Writes the map's surface as one mesh file per frame, OUT/PREFIX_FRAME.EXT with the frame on 4 digits (OBJ by MorphoMap's writer, with the darts' texture coordinates and normals as vt and vn and the faces' materials as usemtl and a .mtl beside each frame; PLY, OFF or STL through OpenMesh), one mesh vertex per vertex cell, so the lips of a tear are separate vertices. The extraction is kept between frames: connectivity is rebuilt only after a topological change, otherwise only positions are copied. Each file is written under a temporary name and renamed, so a file that exists is whole.</doc>
  <param name="format" type="enum" values="obj ply off stl" default="obj" doc="obj, ply, off or stl"/>
  <param name="prefix" type="string" default="frame" doc="file name prefix"/>
  <param name="all_faces" type="bool" default="false" doc="3-maps: every face, not only the boundary"/>
  <param name="up_axis" type="enum" values="z y" default="z" doc="z: the map's axes (MorphoMap, Blender and ParaView are Z-up); y: each position (x, y, z) written as (x, z, -y), for tools that read Y up"/>
  <param name="vtk_series" type="bool" default="false" doc="also write the frames as a VTK series for ParaView, OUT/PREFIX_FRAME.vtu (zlib-compressed) and OUT/PREFIX.pvd, as core.VtkSeries does"/>
  <state reads="gmap frame geometry"/>
</component>
