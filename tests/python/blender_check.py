"""Inside Debian's Blender (blender -b): `import morphomap`, run the fabric example, make the
last frame a Blender mesh, run it again with its sensor written in Python, then the add-on's "Tear with MorphoMap" on the same model. Blender ignores PYTHONPATH (unless --python-use-system-env), so the
module's folder comes in MORPHOMAP_PYTHON_DIR. Any exception fails the test through
--python-exit-code."""
import importlib.util
import os
import sys
import tempfile

sys.path.insert(0, os.environ["MORPHOMAP_PYTHON_DIR"])

import bpy  # noqa: E402  (Blender's own module: this runs in Blender)
import numpy as np  # noqa: E402

import morphomap  # noqa: E402

with tempfile.TemporaryDirectory() as out:
    run = morphomap.open(os.environ["MORPHOMAP_TEST_FABRIC"], out=out)
    numbers, frame0_vertices = [], None
    for frame in run.frames():
        numbers.append(frame.number)
        if frame.number == 0:
            frame0_vertices = len(frame.positions)
    assert numbers == list(range(48)), numbers
    last = run.current
    assert last.components == 2, last.cells
    positions = np.array(last.positions)
    offsets, indices = last.faces
    faces = [indices[offsets[f]:offsets[f + 1]].tolist() for f in range(len(offsets) - 1)]
    mesh = bpy.data.meshes.new("cloth")
    mesh.from_pydata(positions.tolist(), [], faces)
    mesh.validate()
    assert len(mesh.polygons) == len(faces), (len(mesh.polygons), len(faces))
    assert len(mesh.vertices) == len(positions)

# A component written in Python (the python pack, where it is built) in Blender's interpreter:
# python.PairDistance in place of core's gives the same last frame.
if any(c["name"] == "python.PairDistance" for c in morphomap.components()):
    twin = os.path.join(os.path.dirname(os.environ["MORPHOMAP_TEST_FABRIC"]),
                        "python_sensor.model.json")
    with tempfile.TemporaryDirectory() as out:
        run = morphomap.open(twin, out=out)
        for frame in run.frames():
            pass
        assert run.current.cells == last.cells, (run.current.cells, last.cells)
        assert np.array_equal(np.array(run.current.positions), positions)

# The add-on (host/python/blender/morphomap_tear.py): one mesh per frame, swapped on frame change.
spec = importlib.util.spec_from_file_location("morphomap_tear", os.environ["MORPHOMAP_BLENDER_ADDON"])
addon = importlib.util.module_from_spec(spec)
spec.loader.exec_module(addon)
addon.register()
with tempfile.TemporaryDirectory() as out:
    result = bpy.ops.morphomap.tear(model=os.environ["MORPHOMAP_TEST_FABRIC"], out=out)
assert result == {"FINISHED"}, result
obj = bpy.data.objects["model"]
assert len(obj[addon.MESHES_KEY]) == 48
scene = bpy.context.scene
scene.frame_set(0)
assert len(obj.data.vertices) == frame0_vertices, (len(obj.data.vertices), frame0_vertices)
scene.frame_set(47)
assert len(obj.data.vertices) == len(positions), (len(obj.data.vertices), len(positions))
assert len(obj.data.polygons) == len(faces)
assert np.allclose([v.co[:] for v in obj.data.vertices], positions, atol=1e-6)
scene.frame_set(200)  # past the end: the last frame is held
assert len(obj.data.vertices) == len(positions)
# a model that does not load: the operator reports the engine's located message (an exception
# in blender -b, where a reported error is raised)
try:
    bpy.ops.morphomap.tear(model="/nonexistent/model.json", out=tempfile.gettempdir())
    raise AssertionError("a missing model was run")
except RuntimeError as e:
    assert "/nonexistent/model.json: 1 problem" in str(e), str(e)
    assert "cannot open the model file" in str(e), str(e)

print("morphomap %s in Blender %s (Python %s): %d frames, %d faces, %d pieces"
      % (morphomap.__version__, bpy.app.version_string, sys.version.split()[0], len(numbers),
         len(faces), last.components))
