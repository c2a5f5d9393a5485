"""MorphoMap run import: File > Import > MorphoMap run folder makes ONE object from the per-frame
OBJ files a run wrote (core.MeshSequence: PREFIX_NNNN.obj), and its mesh follows the frames as the
timeline plays: timeline frame N shows the file numbered N (the run numbers its files from its
first frame; between files and outside the run the nearest earlier one, or the first, is held).

The topology changes from frame to frame (a tear adds vertices), so neither shape keys nor a mesh
cache modifier can hold it: a frame-change handler replaces the mesh's geometry from the frame's
file, parsed once and kept in a bounded cache. Installed from morphomap_blender_addon.zip, which
the MorphoMap build makes (docs/meshes.md, "Back into Blender")."""
import os

import bpy
from bpy.app.handlers import persistent

from . import frames
from .mesh_fill import fill_mesh

bl_info = {
    "name": "MorphoMap run import",
    "author": "MorphoMap",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > MorphoMap run folder",
    "description": "Imports a MorphoMap run folder as one object whose mesh follows the frames",
    "category": "Import-Export",
}

RUN_KEY = "morphomap_run"       # on the object: {"folder", "prefix"} of its run
SHOWN_KEY = "morphomap_shown"   # on the mesh: the file (and its version) it holds now

_cache = frames.FrameCache()
_runs = {}  # (folder, prefix) -> (folder's mtime, RunFolder): rescanned when the folder changes


def run_folder(folder, prefix):
    """The run's frame files, scanned again only when the folder's listing has changed."""
    mtime = os.stat(folder).st_mtime_ns
    known = _runs.get((folder, prefix))
    if known is None or known[0] != mtime:
        known = (mtime, frames.RunFolder(folder, prefix))
        _runs[(folder, prefix)] = known
    return known[1]


def show_frame(obj, frame_number):
    """Puts the file for timeline frame `frame_number` into the object's mesh, unless it is there
    already (the same file, unchanged since)."""
    run = obj[RUN_KEY]
    path = run_folder(bpy.path.abspath(run["folder"]), run["prefix"]).path_for(frame_number)
    shown = "%s:%d:%d" % frames.FrameCache.key(path)
    mesh = obj.data
    if mesh.get(SHOWN_KEY) != shown:
        fill_mesh(mesh, _cache.get(path))
        mesh[SHOWN_KEY] = shown


_reported = set()  # problems already printed, so a broken frame is not reported on every redraw


@persistent  # stays registered when another .blend is opened: its imported runs play too
def on_frame_change(scene, *_):
    for obj in scene.objects:
        if obj.type != "MESH" or RUN_KEY not in obj:
            continue
        try:
            show_frame(obj, scene.frame_current)
        except (OSError, ValueError) as e:  # the mesh keeps the last frame that read
            if str(e) not in _reported:
                _reported.add(str(e))
                print("MorphoMap run import: %s: %s" % (obj.name, e))


def set_scene_range(scene, run, fps):
    """The scene plays the run: its frame range, at `fps`, else the motion's rate from run.json,
    else 24."""
    scene.frame_start = run.first
    scene.frame_end = run.last
    fps = fps or run.frame_rate or 24.0
    whole = max(1, round(fps))
    scene.render.fps = whole
    scene.render.fps_base = whole / fps


class IMPORT_SCENE_OT_morphomap_run(bpy.types.Operator):
    """Import a MorphoMap run folder as one object whose mesh follows the frames"""
    bl_idname = "import_scene.morphomap_run"
    bl_label = "Import MorphoMap run"
    bl_options = {"REGISTER", "UNDO"}

    directory: bpy.props.StringProperty(name="Run folder", subtype="DIR_PATH")
    filter_folder: bpy.props.BoolProperty(default=True, options={"HIDDEN"})
    prefix: bpy.props.StringProperty(
        name="Prefix", description="The sequence PREFIX_NNNN.obj to import, when the folder holds "
        "several (core.MeshSequence's prefix); empty: the only one")
    fps: bpy.props.FloatProperty(
        name="Frame rate", description="Frames per second; 0: the motion's, as run.json records it "
        "(24 when it does not)", default=0.0, min=0.0, max=1000.0)
    set_scene: bpy.props.BoolProperty(
        name="Set the scene's range", default=True,
        description="The scene's first and last frames and rate become the run's")

    def invoke(self, context, _event):
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        try:
            run = frames.RunFolder(bpy.path.abspath(self.directory), self.prefix)
        except (OSError, ValueError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        obj = bpy.data.objects.new(run.prefix, bpy.data.meshes.new(run.prefix))
        obj[RUN_KEY] = {"folder": run.folder, "prefix": run.prefix}
        context.collection.objects.link(obj)
        if self.set_scene:
            set_scene_range(context.scene, run, self.fps)
        try:
            show_frame(obj, context.scene.frame_current)
        except (OSError, ValueError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        for other in context.selected_objects:
            other.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        if run.failure:
            self.report({"WARNING"}, "the run failed at frame %s: %s"
                        % (run.failure.get("frame"), run.failure.get("message")))
        self.report({"INFO"}, "MorphoMap: %d frames (%d to %d) of %s"
                    % (len(run.numbers), run.first, run.last, run.prefix))
        return {"FINISHED"}


def menu_import(self, _context):
    self.layout.operator(IMPORT_SCENE_OT_morphomap_run.bl_idname, text="MorphoMap run folder")


def register():
    bpy.utils.register_class(IMPORT_SCENE_OT_morphomap_run)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)
    if on_frame_change not in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.append(on_frame_change)


def unregister():
    if on_frame_change in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(on_frame_change)
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.utils.unregister_class(IMPORT_SCENE_OT_morphomap_run)
    _cache.clear()
    _runs.clear()
    _reported.clear()
