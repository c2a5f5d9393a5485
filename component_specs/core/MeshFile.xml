<component name="MeshFile" family="io">
  <doc>A polygon surface mesh read from the model input named by `input` (OBJ, PLY, OFF or STL, by extension; OBJ by MorphoMap's reader, the others through OpenMesh's) as a 2-map: 2k darts per k-gon, alpha_2 sewn across every edge with two faces (boundary edges stay free), one vertex cell per vertex with its "position" and "source_vertex" (its index in the file), an OBJ's per-corner texture coordinates and normals as "uv" and "normal" on the darts (an unsew keeps each lip's), face colours as a "color" attribute when the file has them. The faces are taken as the file lists them, any orientation. Refuses, naming the file, the element and the rule: an edge with more than two faces, a vertex whose faces form several fans (unless `split_nonmanifold_vertices`), a face visiting a vertex twice. For an initial_geometry line.</doc>
  <param name="input" type="string" default="mesh" doc="the name of the model input holding the mesh file"/>
  <param name="split_nonmanifold_vertices" type="bool" default="false" doc="make each fan of a bow-tie vertex a vertex cell of its own instead of refusing it"/>
  <param name="weld_equal_positions" type="bool" default="false" doc="treat vertices with exactly equal positions as one (soups that repeat corners)"/>
  <state writes="gmap"/>
</component>
