<component name="MeshSequence" family="io">
  <doc>Writes the map's surface as one mesh file per frame, OUT/PREFIX_FRAME.EXT with the frame on 4 digits (OBJ, PLY, OFF or STL, through OpenMesh), one mesh vertex per vertex cell, so the lips of a tear are separate vertices. The extraction is kept between frames: connectivity is rebuilt only after a topological change, otherwise only positions are copied. Each file is written under a temporary name and renamed, so a file that exists is whole.</doc>
  <param name="format" type="enum" values="obj ply off stl" default="obj" doc="obj, ply, off or stl"/>
  <param name="prefix" type="string" default="frame" doc="file name prefix"/>
  <param name="all_faces" type="bool" default="false" doc="3-maps: every face, not only the boundary"/>
  <state reads="gmap frame geometry"/>
</component>
