"""Blender add-on: "Tear with MorphoMap" runs a MorphoMap model inside Blender's own process
(`import morphomap`, docs/python.md) and builds the animated result: one mesh per frame, swapped
on the object as the scene's frame changes (the topology changes from frame to frame, so shape
keys cannot hold it).

Install: Edit > Preferences > Add-ons > Install..., this file. The module is looked for in
MORPHOMAP_PYTHON_DIR, then beside an installed MorphoMap (<prefix>/share/morphomap/blender/ ->
<prefix>/lib/morphomap/python), then on sys.path.
"""
import json
import os
import sys

import bpy
import numpy as np

bl_info = {
    "name": "MorphoMap: Tear with MorphoMap",
    "blender": (3, 4, 0),
    "category": "Object",
    "description": "Runs a MorphoMap model in-process and builds its animated, torn mesh",
}

MESHES_KEY = "morphomap_frames"  # on the object: the frames' mesh names, by frame number


def import_morphomap():
    here = os.path.dirname(os.path.abspath(__file__))
    for folder in (os.environ.get("MORPHOMAP_PYTHON_DIR"),
                   os.path.join(here, "..", "..", "..", "lib", "morphomap", "python")):
        if folder and os.path.isdir(folder) and folder not in sys.path:
            sys.path.insert(0, folder)
    import morphomap
    return morphomap


def frame_mesh(name, frame):
    """A Blender mesh of the frame (positions copied: the view is valid until the next step)."""
    positions = np.array(frame.positions)
    offsets, indices = frame.faces
    faces = [indices[offsets[f]:offsets[f + 1]].tolist() for f in range(len(offsets) - 1)]
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(positions.tolist(), [], faces)
    mesh.validate()
    return mesh


def show_frame(scene, *_):
    """frame_change_post: every torn object shows the mesh of the scene's frame (held at the ends)."""
    for obj in scene.objects:
        names = obj.get(MESHES_KEY)
        if not names:
            continue
        numbers = sorted(int(n) for n in names.keys())
        wanted = min(max(scene.frame_current, numbers[0]), numbers[-1])
        number = max(n for n in numbers if n <= wanted)
        mesh = bpy.data.meshes.get(names[str(number)])
        if mesh is not None and obj.data != mesh:
            obj.data = mesh


class MORPHOMAP_OT_tear(bpy.types.Operator):
    """Run a MorphoMap model and build its animated result"""
    bl_idname = "morphomap.tear"
    bl_label = "Tear with MorphoMap"
    bl_options = {"REGISTER", "UNDO"}

    model: bpy.props.StringProperty(name="Model", subtype="FILE_PATH")
    overrides: bpy.props.StringProperty(
        name="Set", description='JSON object of overrides, e.g. {"sense.threshold": 1.3}',
        default="{}")
    out: bpy.props.StringProperty(name="Output folder", subtype="DIR_PATH",
                                  default="//morphomap-out")

    def execute(self, context):
        morphomap = import_morphomap()
        try:
            run = morphomap.open(bpy.path.abspath(self.model), set=json.loads(self.overrides),
                                 out=bpy.path.abspath(self.out))
            name = os.path.splitext(os.path.basename(self.model))[0]
            names = {}
            for frame in run.frames():
                names[str(frame.number)] = frame_mesh("%s.%04d" % (name, frame.number), frame).name
        except (morphomap.Error, ValueError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        first = bpy.data.meshes[names[min(names, key=int)]]
        obj = bpy.data.objects.new(name, first)
        obj[MESHES_KEY] = names
        context.collection.objects.link(obj)
        show_frame(context.scene)
        self.report({"INFO"}, "MorphoMap: %d frames of %s" % (len(names), self.model))
        return {"FINISHED"}


def menu(self, _context):
    self.layout.operator(MORPHOMAP_OT_tear.bl_idname)


def register():
    bpy.utils.register_class(MORPHOMAP_OT_tear)
    bpy.types.VIEW3D_MT_object.append(menu)
    if show_frame not in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.append(show_frame)


def unregister():
    if show_frame in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(show_frame)
    bpy.types.VIEW3D_MT_object.remove(menu)
    bpy.utils.unregister_class(MORPHOMAP_OT_tear)
