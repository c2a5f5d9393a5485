"""A frame (frames.Frame) written into a Blender mesh in place: the object keeps one mesh, whose
geometry is replaced, so its materials, modifiers and name stay while the topology changes."""
import bpy
import numpy as np

UV_NAME = "UVMap"  # Blender's own default name, what its OBJ importer and primitives use
COLOR_NAME = "Color"  # what Blender's PLY importer names a mesh's vertex colours


def _use_texture(material, image_file):
    """The image as the material's base colour, read through the UV map (as Blender's OBJ
    importer sets up a map_Kd). A missing image leaves the material its colour."""
    try:
        image = bpy.data.images.load(image_file, check_existing=True)
    except RuntimeError:
        return
    material.use_nodes = True
    nodes = material.node_tree.nodes
    shader = nodes.get("Principled BSDF")
    if shader is None:
        return
    texture = nodes.new("ShaderNodeTexImage")
    texture.image = image
    material.node_tree.links.new(texture.outputs["Color"], shader.inputs["Base Color"])


def material_slots(mesh, frame):
    """Slot index on `mesh` of each of the frame's materials, by name: an existing material of that
    name is used, a missing one made (coloured from the frame's MTL when it has one) and appended
    to the mesh. Slots are never removed, so a material keeps its slot from frame to frame."""
    slots = []
    for name in frame.materials:
        material = bpy.data.materials.get(name)
        if material is None:
            material = bpy.data.materials.new(name)
            if name in frame.mtl_colors:
                material.diffuse_color = frame.mtl_colors[name]
            if name in frame.mtl_textures:
                _use_texture(material, frame.mtl_textures[name])
        if mesh.materials.find(material.name) < 0:
            mesh.materials.append(material)
        slots.append(mesh.materials.find(material.name))
    return np.array(slots, dtype=np.int32)


def _set_face_sizes(mesh, frame):
    mesh.polygons.foreach_set("loop_start", frame.face_starts)
    try:
        mesh.polygons.foreach_set("loop_total", frame.face_sizes)
    except (AttributeError, TypeError, RuntimeError):
        pass  # Blender 4: read-only, the sizes follow from loop_start


def fill_mesh(mesh, frame):
    """Replaces the mesh's geometry by the frame's: vertices, faces, one UV layer per corner (when
    the file has texture coordinates), a colour attribute per vertex (when it has colours) and
    each face's material slot."""
    mesh.clear_geometry()  # keeps the materials; drops the UV layers with the corners
    mesh.vertices.add(len(frame.positions))
    mesh.vertices.foreach_set("co", frame.positions.ravel())
    mesh.loops.add(len(frame.corners))
    mesh.loops.foreach_set("vertex_index", frame.corners)
    mesh.polygons.add(len(frame.face_sizes))
    _set_face_sizes(mesh, frame)
    if frame.materials:
        slots = material_slots(mesh, frame)
        mesh.polygons.foreach_set("material_index", slots[frame.face_materials])
    if frame.uvs is not None:
        layer = mesh.uv_layers.new(name=UV_NAME)
        layer.data.foreach_set("uv", frame.uvs.ravel())
    if frame.vertex_colors is not None:
        colors = mesh.color_attributes.new(COLOR_NAME, "FLOAT_COLOR", "POINT")
        colors.data.foreach_set("color", frame.vertex_colors.ravel())
    mesh.update(calc_edges=True)
    mesh.validate()  # a face with a vertex twice would otherwise reach the viewport as it is
