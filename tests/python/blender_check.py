"""Inside Debian's Blender (blender -b): `import morphomap`, run the fabric example, and make the
last frame a Blender mesh. Blender ignores PYTHONPATH (unless --python-use-system-env), so the
module's folder comes in MORPHOMAP_PYTHON_DIR. Any exception fails the test through
--python-exit-code."""
import os
import sys
import tempfile

sys.path.insert(0, os.environ["MORPHOMAP_PYTHON_DIR"])

import bpy  # noqa: E402  (Blender's own module: this runs in Blender)
import numpy as np  # noqa: E402

import morphomap  # noqa: E402

with tempfile.TemporaryDirectory() as out:
    run = morphomap.open(os.environ["MORPHOMAP_TEST_FABRIC"], out=out)
    numbers = [frame.number for frame in run.frames()]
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
print("morphomap %s in Blender %s (Python %s): %d frames, %d faces, %d pieces"
      % (morphomap.__version__, bpy.app.version_string, sys.version.split()[0], len(numbers),
         len(faces), last.components))
