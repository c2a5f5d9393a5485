<component name="VoxelizedMesh" family="io">
  <doc>A closed surface mesh, read from the model input named by `input` (OBJ, PLY, OFF or STL), filled with cubes: a voxel grid centred on the mesh's bounding box with `resolution` voxels along its longest side (or voxels of edge `voxel_size`), a voxel kept when its centre is inside the surface, the kept voxels as a 3-map of hexahedra sewn along alpha_3 between face neighbours, with vertex positions; with `fit_surface` its outer vertices lie on the source surface. Refuses an open surface (naming a boundary edge), a surface that is not a manifold 2-map (unless method is soup), and a grid with no voxel inside. For an initial_geometry line.</doc>
  <param name="input" type="string" default="mesh" doc="the name of the model input holding the closed mesh file"/>
  <param name="resolution" type="int" default="32" min="1" max="4096" doc="voxels along the longest side of the bounding box"/>
  <param name="voxel_size" type="real" default="0" min="0" doc="when positive, the voxel edge length instead of resolution"/>
  <param name="inside_test" type="enum" values="ray_parity winding_number" default="ray_parity" doc="ray_parity (fast) or winding_number (every triangle per voxel; a cross-check)"/>
  <param name="method" type="enum" values="surface soup" default="surface" doc="surface (the file must be a manifold closed surface, refused otherwise) or soup (the file's faces as a triangle soup: any number of faces per edge, orientations may disagree, duplicated faces count once; for scanned meshes such as the Stanford dragon)"/>
  <param name="largest_component_only" type="bool" default="false" doc="keep only the largest set of face-connected voxels (thin parts of a coarse scan come out as islands or touch along an edge only)"/>
  <param name="fit_surface" type="bool" default="true" doc="move the vertices of the solid's outer faces onto the closest point of the source surface (and spread the move a few rings inward, never folding a hexahedron), so that the solid keeps the source's shape at rest rather than its voxels' staircase; the animators carry these rest positions"/>
  <param name="weld_equal_positions" type="bool" default="false" doc="treat vertices with exactly equal positions as one (soups that repeat corners)"/>
  <state writes="gmap"/>
</component>
