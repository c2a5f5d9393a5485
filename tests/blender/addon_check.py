"""Inside Debian's Blender (blender -b, run by run_addon_in_blender.py): installs and enables the
add-on from its zip, imports a run folder of examples/own_mesh and checks, frame by frame, the
object's mesh against the OBJ files themselves (read here on their own, not by the add-on); then
materials, held frames and a folder without run.json on a small run written here, the handler
after the file is saved and opened again, and that disabling the add-on removes it. Any exception
fails the test through --python-exit-code.

    blender -b --factory-startup --python-exit-code 1 --python addon_check.py -- ZIP RUN_DIR SCRATCH
"""
import json
import os
import sys

import bpy
import numpy as np

ZIP, RUN_DIR, SCRATCH = sys.argv[sys.argv.index("--") + 1:]
MODULE = "morphomap_import"


def read_obj(path):
    """The file as MorphoMap writes it (f v/t corners, indices from 1): positions, per corner the
    vertex (from 0) and the UV, and the face count."""
    positions, texcoords, corner_v, corner_uv, faces = [], [], [], [], 0
    with open(path) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "v":
                positions.append([float(w) for w in words[1:4]])
            elif words and words[0] == "vt":
                texcoords.append([float(w) for w in words[1:3]])
            elif words and words[0] == "f":
                faces += 1
                for corner in words[1:]:
                    v, t = corner.split("/")[:2]
                    corner_v.append(int(v) - 1)
                    corner_uv.append(texcoords[int(t) - 1])
    return np.array(positions), np.array(corner_v), np.array(corner_uv), faces


def mesh_arrays(mesh):
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    loops = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loops)
    return co.reshape(-1, 3), loops


def check_frame(obj, path):
    """The object's mesh is the file's: its vertices, faces, corners, one UV layer, every UV."""
    positions, corner_v, corner_uv, faces = read_obj(path)
    mesh = obj.data
    name = os.path.basename(path)
    assert len(mesh.vertices) == len(positions), (name, len(mesh.vertices), len(positions))
    assert len(mesh.polygons) == faces, (name, len(mesh.polygons), faces)
    assert len(mesh.loops) == len(corner_v), (name, len(mesh.loops), len(corner_v))
    assert len(mesh.uv_layers) == 1, (name, [layer.name for layer in mesh.uv_layers])
    co, loops = mesh_arrays(mesh)
    assert np.allclose(co, positions, rtol=0, atol=1e-6), name
    assert np.array_equal(loops, corner_v), name
    uv = np.empty(len(mesh.loops) * 2, dtype=np.float32)
    mesh.uv_layers[0].data.foreach_get("uv", uv)
    assert np.allclose(uv.reshape(-1, 2), corner_uv, rtol=0, atol=1e-6), name
    return co


def install_addon():
    user_addons = bpy.utils.user_resource("SCRIPTS", path="addons")
    assert user_addons.startswith(SCRATCH), ("not the scratch user folder", user_addons)
    bpy.ops.preferences.addon_install(filepath=ZIP)
    assert os.path.isfile(os.path.join(user_addons, MODULE, "__init__.py")), user_addons
    bpy.ops.preferences.addon_enable(module=MODULE)
    assert hasattr(bpy.types, "IMPORT_SCENE_OT_morphomap_run"), "the operator is not registered"
    assert our_handlers(), "no frame_change_post handler"


def our_handlers():
    return [h for h in bpy.app.handlers.frame_change_post if h.__module__.startswith(MODULE)]


def check_own_mesh_run():
    """The run of examples/own_mesh: one object that follows the files from first to last."""
    with open(os.path.join(RUN_DIR, "run.json")) as f:
        run = json.load(f)
    first, last = run["first_frame"], run["last_frame"]
    # Blender's PC2 started at its frame 1: file N shows at timeline frame N + 1
    offset = run["motion"]["start_frame"]
    assert offset == 1, run["motion"]
    path = os.path.join(RUN_DIR, "cloth_%04d.obj")
    result = bpy.ops.import_scene.morphomap_run(directory=RUN_DIR)
    assert result == {"FINISHED"}, result
    scene = bpy.context.scene
    assert [o.name for o in scene.objects] == ["cloth"], [o.name for o in scene.objects]
    assert len(bpy.data.objects) == 1 and len(bpy.data.meshes) == 1
    obj = scene.objects["cloth"]
    scene_range = (scene.frame_start, scene.frame_end)
    assert scene_range == (first + offset, last + offset), scene_range
    assert scene.render.fps == 24 and scene.render.fps_base == 1.0, "the motion's rate"
    scene.frame_set(first + offset)
    at_first = check_frame(obj, path % first)
    scene.frame_set(first + offset + 10)
    at_ten = check_frame(obj, path % (first + 10))
    assert len(at_ten) == len(at_first) and not np.allclose(at_ten, at_first), "nothing moved"
    scene.frame_set(last + offset)
    at_last = check_frame(obj, path % last)
    assert len(at_last) > len(at_first), ("the tear adds vertices", len(at_first), len(at_last))
    scene.frame_set(last + offset + 7)  # after the run: its last frame is held
    check_frame(obj, path % last)
    assert obj.data.name == "cloth" and len(bpy.data.meshes) == 1, "the mesh is replaced in place"
    # the source's material with its texture, and the tear's own material on the faces along it
    names = [m.name for m in obj.data.materials]
    assert names == ["Cloth", "torn"], names
    torn = np.zeros(len(obj.data.polygons), dtype=np.int32)
    obj.data.polygons.foreach_get("material_index", torn)
    assert 0 < np.count_nonzero(torn == 1) < len(torn), ("faces along the tear", np.bincount(torn))
    images = [n.image for n in obj.data.materials[0].node_tree.nodes if n.type == "TEX_IMAGE"]
    assert images and images[0].filepath.endswith("cloth_uv.png"), images
    assert images[0].size[0] == 256, "the UV grid loaded"
    return obj, first, last


def write_small_run(folder):
    """Two frames, 3 and 5, without run.json: materials by usemtl (an MTL for one of them),
    negative indices, v//n corners, a face without texture coordinates and, in frame 5, vertex
    colours."""
    os.makedirs(folder)
    with open(os.path.join(folder, "box.mtl"), "w") as f:
        f.write("newmtl blue\nKd 0 0 1\nd 0.5\n")
    square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
    with open(os.path.join(folder, "box_0003.obj"), "w") as f:
        f.write("mtllib box.mtl\n" + square + "usemtl red\nf 1/1 2/2 3/3\nusemtl blue\n"
                "f -4//1 -2//1 -1//1\n")
    with open(os.path.join(folder, "box_0005.obj"), "w") as f:
        f.write(square.replace("v 1 1 0", "v 1 1 0 0.25 0.5 0.75")
                + "v 2 0 0 1 0 0\nusemtl blue\nf 1/1/1 2/2/1 3/3/1 4/1/1\nf 2 5 3\n")


def check_small_run():
    """Materials by name (an existing one reused, a missing one made with the MTL's colour), the
    scene range from the files alone, a frame between two files holding the earlier one."""
    bpy.ops.wm.read_homefile(use_empty=True)  # read_factory_settings would disable the add-on
    red = bpy.data.materials.new("red")
    folder = os.path.join(SCRATCH, "small")
    write_small_run(folder)
    assert bpy.ops.import_scene.morphomap_run(directory=folder) == {"FINISHED"}
    scene = bpy.context.scene
    obj = scene.objects["box"]
    assert (scene.frame_start, scene.frame_end) == (3, 5), (scene.frame_start, scene.frame_end)
    scene.frame_set(4)  # between the files: frame 3's
    mesh = obj.data
    assert [m.name for m in mesh.materials] == ["red", "blue"], [m.name for m in mesh.materials]
    assert mesh.materials["red"] == red, "the existing material is used"
    assert tuple(mesh.materials["blue"].diffuse_color) == (0, 0, 1, 0.5)
    assert [p.material_index for p in mesh.polygons] == [0, 1]
    assert [list(p.vertices) for p in mesh.polygons] == [[0, 1, 2], [0, 2, 3]]
    uv = [tuple(mesh.uv_layers[0].data[i].uv) for i in range(len(mesh.loops))]
    assert uv == [(0, 0), (1, 0), (1, 1), (0, 0), (0, 0), (0, 0)], uv
    assert len(mesh.color_attributes) == 0, "frame 3 has no vertex colours"
    for _ in range(2):  # the same frame twice: one colour attribute, not a second one
        scene.frame_set(4)
        scene.frame_set(5)
    assert [len(p.vertices) for p in mesh.polygons] == [4, 3]
    assert [p.material_index for p in mesh.polygons] == [1, 1], "blue keeps its slot"
    assert len(mesh.vertices) == 5 and len(mesh.uv_layers) == 1
    assert [c.name for c in mesh.color_attributes] == ["Color"], list(mesh.color_attributes)
    colors = [tuple(c.color) for c in mesh.color_attributes["Color"].data]
    white = (1, 1, 1, 1)
    assert colors == [white, white, (0.25, 0.5, 0.75, 1), white, (1, 0, 0, 1)], colors
    scene.frame_set(3)
    assert len(mesh.color_attributes) == 0, "back at frame 3, the colours are gone"


def check_reload_and_disable(saved, first, last):
    """Saved at the last frame and opened again, the object still follows the frames (the handler
    is persistent); the add-on disabled, its handler is gone."""
    bpy.ops.wm.open_mainfile(filepath=saved)
    assert our_handlers(), "the handler did not survive opening a file"
    scene = bpy.context.scene
    obj = scene.objects["cloth"]
    scene.frame_set(first)
    check_frame(obj, os.path.join(RUN_DIR, "cloth_%04d.obj" % first))
    bpy.ops.preferences.addon_disable(module=MODULE)
    assert not our_handlers(), our_handlers()
    vertices = len(obj.data.vertices)
    scene.frame_set(last)
    assert len(obj.data.vertices) == vertices, "the mesh still follows with the add-on disabled"


def check_refusal():
    """A folder without frame files is refused with a message naming it (an error report raises
    in blender -b)."""
    try:
        bpy.ops.import_scene.morphomap_run(directory=SCRATCH)
    except RuntimeError as e:
        assert "no frame files" in str(e) and SCRATCH in str(e), str(e)
    else:
        raise AssertionError("a folder without frames was imported")


bpy.ops.wm.read_factory_settings(use_empty=True)
install_addon()
obj, first, last = check_own_mesh_run()
vertices_at_last = len(obj.data.vertices)
check_refusal()
saved = os.path.join(SCRATCH, "own_mesh.blend")
bpy.ops.wm.save_as_mainfile(filepath=saved)
check_small_run()
check_reload_and_disable(saved, first, last)
print("MorphoMap run import in Blender %s: frames %d to %d, %d vertices at the last"
      % (bpy.app.version_string, first, last, vertices_at_last))
