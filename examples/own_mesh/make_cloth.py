"""Makes cloth.obj and cloth.pc2 with Blender itself, as a user would: a plane centred at the
origin (not moved) with its UV map, held by its left edge while a hook pulls the upper part of its right edge away,
simulated as cloth, exported with Blender's own OBJ exporter (the mesh at rest, with UVs and a
material textured with Blender's UV grid: cloth.mtl, cloth_uv.png) and PC2
exporter (the cloth's vertices, every frame).

    blender -b --factory-startup --python-exit-code 1 --python make_cloth.py -- OUT_DIR

Both exporters write Y-up (OBJ: forward -Z, up Y; PC2: "convert to Y-up"), so they agree.
"""
import os
import sys

import addon_utils
import bpy

out = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else os.path.dirname(__file__)
os.makedirs(out, exist_ok=True)
FRAMES = 40

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.frame_start, scene.frame_end = 1, FRAMES

# a 2 x 2 plane of 16 x 16 quads at the origin, with the primitive's UV map
bpy.ops.mesh.primitive_grid_add(x_subdivisions=17, y_subdivisions=17, size=2.0, location=(0, 0, 0))
cloth = bpy.context.active_object
cloth.name = "cloth"
mesh = cloth.data
left = [v.index for v in mesh.vertices if v.co.x < -0.99]
# only the upper part of the right edge is pulled: the stress gathers there, and so does the tear
right = [v.index for v in mesh.vertices if v.co.x > 0.99 and v.co.y > 0.6]
pins = cloth.vertex_groups.new(name="pins")
pins.add(left + right, 1.0, "REPLACE")
pulled = cloth.vertex_groups.new(name="pulled")
pulled.add(right, 1.0, "REPLACE")

# a material with Blender's UV grid as its texture, saved beside the mesh: the frames come back
# with the material and its texture, and the grid shows that each lip keeps its UVs
grid = bpy.data.images.new("cloth_uv", 256, 256)
grid.generated_type = "UV_GRID"
grid.filepath_raw = os.path.join(out, "cloth_uv.png")
grid.file_format = "PNG"
grid.save()
material = bpy.data.materials.new("Cloth")
material.use_nodes = True
texture = material.node_tree.nodes.new("ShaderNodeTexImage")
texture.image = grid
shader = material.node_tree.nodes["Principled BSDF"]
material.node_tree.links.new(texture.outputs["Color"], shader.inputs["Base Color"])
mesh.materials.append(material)

# the right edge follows an empty that moves away along +x, then up
handle = bpy.data.objects.new("handle", None)
scene.collection.objects.link(handle)
handle.location = (0, 0, 0)
handle.keyframe_insert("location", frame=1)
handle.location = (0.2, 0, 0)
handle.keyframe_insert("location", frame=10)
handle.location = (1.2, 0, 0.6)
handle.keyframe_insert("location", frame=FRAMES)
hook = cloth.modifiers.new("hook", "HOOK")
hook.object = handle
hook.vertex_group = "pulled"

sim = cloth.modifiers.new("cloth", "CLOTH")
sim.settings.vertex_group_mass = "pins"
sim.settings.quality = 5
sim.settings.tension_stiffness = 40
sim.point_cache.frame_start, sim.point_cache.frame_end = 1, FRAMES
for f in range(1, FRAMES + 1):  # steps the simulation into its cache
    scene.frame_set(f)
scene.frame_set(1)

bpy.ops.object.select_all(action="DESELECT")
cloth.select_set(True)
bpy.context.view_layer.objects.active = cloth
# the mesh at rest, with its UVs and material (cloth.mtl), without the modifiers (frame 1:
# nothing moved yet)
bpy.ops.wm.obj_export(filepath=os.path.join(out, "cloth.obj"), export_selected_objects=True,
                      apply_modifiers=False, export_uv=True, export_normals=False,
                      export_materials=True, path_mode="RELATIVE")
# the cloth's vertices, every frame, through Blender's own PC2 exporter
addon_utils.enable("io_export_pc2", default_set=True)
bpy.ops.export_shape.pc2(filepath=os.path.join(out, "cloth.pc2"), range_start=1,
                         range_end=FRAMES, sampling="1")
print(f"made {out}/cloth.obj ({len(mesh.vertices)} vertices), cloth.mtl, cloth_uv.png and "
      f"cloth.pc2 ({FRAMES} frames)")
