"""`import morphomap` against the fabric example (docs/python.md).

Run by ctest (tests/python/CMakeLists.txt) with Debian's /usr/bin/python3, PYTHONPATH naming the
module's build folder and MORPHOMAP_TEST_* naming the example, the test pack and the CLI.
"""
import os
import subprocess
import tempfile
import unittest

import numpy as np

import morphomap

FABRIC = os.environ["MORPHOMAP_TEST_FABRIC"]
PLATE = os.path.join(os.path.dirname(FABRIC), "..", "plate_cracks", "model.json")
TEST_PACKS = os.environ["MORPHOMAP_TEST_TEST_PACKS"]
CLI = os.environ["MORPHOMAP_TEST_CLI"]


def read_obj(path):
    """Vertices (V, 3) and faces (lists of 0-based indices) of an OBJ file."""
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "v":
                vertices.append([float(x) for x in parts[1:4]])
            elif parts and parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:]])
    return np.array(vertices), faces


def centroids(vertices, faces):
    return np.array([vertices[f].mean(axis=0) for f in faces])


def pieces(offsets, indices):
    """Connected components of the faces (sharing a vertex), by union-find."""
    parent = {}

    def find(v):
        while parent.setdefault(v, v) != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for f in range(len(offsets) - 1):
        corners = indices[offsets[f]:offsets[f + 1]]
        for c in corners[1:]:
            parent[find(int(c))] = find(int(corners[0]))
    return len({find(int(v)) for v in indices})


class Run(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def open(self, **kwargs):
        return morphomap.open(FABRIC, out=self.out, **kwargs)

    def test_the_issue_snippet_steps_every_frame_in_order(self):
        run = self.open(set={"sense.threshold": 1.3})
        numbers = []
        for frame in run.frames():
            numbers.append(frame.number)
            p = frame.positions
            self.assertEqual(p.dtype, np.float32)
            self.assertEqual(p.shape[1], 3)
            offsets, indices = frame.faces
            self.assertEqual(offsets.dtype, np.int32)
            self.assertEqual(offsets[-1], len(indices))
            self.assertTrue(np.all(np.diff(offsets) == 4))  # a quad grid
            self.assertLess(indices.max(), len(p))
            self.assertEqual(frame.cells[-1], frame.components)
        self.assertEqual(numbers, list(range(0, 48)))
        self.assertFalse(run.step())

    def check_against_the_exported_meshes(self, run, prefix, numbers):
        """The OBJ files core.MeshSequence writes are an independent reading of the same map: the
        faces' centroids, from the positions view indexed by the faces, are theirs."""
        for frame in run.frames():
            if frame.number not in numbers:
                continue
            offsets, indices = frame.faces
            faces = [indices[offsets[f]:offsets[f + 1]] for f in range(len(offsets) - 1)]
            ours = centroids(frame.positions.astype(np.float64), faces)
            v, f = read_obj(os.path.join(self.out, "%s_%04d.obj" % (prefix, frame.number)))
            theirs = centroids(v, f)
            self.assertEqual(len(ours), len(theirs))
            gaps = np.linalg.norm(ours[:, None, :] - theirs[None, :, :], axis=2).min(axis=1)
            self.assertLess(gaps.max(), 1e-5, "frame %d" % frame.number)

    def test_a_2_maps_positions_and_faces_are_the_exported_meshes(self):
        self.check_against_the_exported_meshes(self.open(), "cloth", (0, 30, 47))

    def test_a_3_maps_boundary_faces_are_the_exported_meshes(self):
        run = morphomap.open(PLATE, out=self.out)
        self.check_against_the_exported_meshes(run, "plate", (0, 35))
        self.assertGreater(run.current.components, 1)  # it cracked

    def test_the_cloth_tears_into_two_pieces(self):
        run = self.open()
        frames = list(run.frames())
        self.assertEqual(frames[0].components, 1)
        self.assertEqual(frames[-1].components, 2)  # the example's README: "in two pieces"
        offsets, indices = run.current.faces
        self.assertEqual(pieces(offsets, indices), 2)

    def test_every_unsewn_link_is_one_more_edge(self):
        """An alpha_2 unsew splits one edge cell in two: the edge count the frame reports grows by
        the number of darts core.Unsew reports on its outlet, frame by frame."""
        run = self.open()
        edges = None
        torn = 0
        for frame in run.frames():
            unsewn = len(run.outlet("tear", "unsewn"))
            if edges is not None:
                self.assertEqual(frame.cells[1] - edges, unsewn, "frame %d" % frame.number)
            edges = frame.cells[1]
            torn += unsewn
        self.assertGreater(torn, 0)

    def test_positions_are_a_view_that_keeps_the_run_alive(self):
        run = self.open()
        frame = next(run.frames())
        a, b = frame.positions, frame.positions
        self.assertTrue(np.shares_memory(a, b))
        self.assertFalse(a.flags.owndata)
        self.assertFalse(a.flags.writeable)
        self.assertIsInstance(a.base, morphomap.Run)
        kept = np.array(a)
        del run
        self.assertTrue(np.array_equal(a, kept))  # the view still reads the engine's memory

    def test_a_frame_refuses_its_views_once_the_run_has_stepped_on(self):
        run = self.open()
        frames = run.frames()
        first = next(frames)
        next(frames)
        with self.assertRaisesRegex(morphomap.StaleFrameError, "frame 0's positions"):
            first.positions
        with self.assertRaises(morphomap.StaleFrameError):
            first.faces
        self.assertEqual(first.number, 0)  # the counts are a snapshot, still there
        self.assertGreater(first.cells[0], 0)

    def test_step_to_the_end_of_a_line_then_read_its_outlets(self):
        run = self.open(set={"sense.threshold": 1.3})
        sensed = 0
        while run.step(line="modification"):
            self.assertEqual(run.position["line"], "modification_update")
            pairs = run.outlet("sense", "pairs")
            stretch = run.outlet("sense", "max_stretch")
            self.assertEqual(pairs.dtype, np.uint32)
            self.assertEqual(pairs.shape[1:], (2,))
            self.assertIsInstance(stretch, float)
            # the same component's two outlets agree: pairs only where something passed 1.3
            self.assertEqual(len(pairs) > 0, stretch > 1.3)
            sensed += len(pairs)
        self.assertGreater(sensed, 0)

    def test_before_the_first_step_there_is_no_map(self):
        run = self.open()
        self.assertFalse(run.position["initialised"])
        self.assertEqual(run.position["instance"], "simulate")
        self.assertEqual(run.current.positions.shape, (0, 3))
        self.assertEqual(run.current.components, 0)
        with self.assertRaisesRegex(ValueError, "no map yet"):
            run.current.faces

    def test_step_one_component(self):
        run = self.open()
        self.assertTrue(run.step(component="sense"))
        self.assertEqual(run.position["instance"], "select")
        self.assertTrue(run.step("component"))
        self.assertEqual(run.position["instance"], "tear")

    def test_a_threshold_nothing_reaches_tears_nothing(self):
        run = self.open(set={"sense.threshold": 1e6})
        sensed = 0
        while run.step(line="modification"):
            sensed += len(run.outlet("sense", "pairs"))
        self.assertEqual(sensed, 0)
        self.assertEqual(run.current.components, 1)

    def test_components_are_the_packs_specs(self):
        specs = {c["name"]: c for c in morphomap.components()}
        pair_distance = specs["core.PairDistance"]
        self.assertIn("threshold", [p["name"] for p in pair_distance["params"]])
        self.assertIn("pairs", [o["name"] for o in pair_distance["outlets"]])


class Errors(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write_model(self, name, text):
        model = os.path.join(self.tmp.name, name)
        with open(model, "w") as f:
            f.write(text)
        return model

    def check_like_the_command_line(self, error, model, *args):
        cli = subprocess.run([CLI, "run", model, "--quiet", "--out", self.tmp.name, *args],
                             capture_output=True, text=True)
        self.assertEqual(cli.returncode, 2, cli.stderr)  # kBadModel
        self.assertIn(str(error), cli.stderr)

    def test_a_model_error_names_the_json_pointer_as_the_command_line_does(self):
        model = self.write_model(
            "bad.json", '{"morphomap": 1, "packs": ["core"], "components": {"grid": {"type":'
            ' "core.QuadGrid", "params": {"width": -1}}}, "lines": {"initial_geometry": ["grid"]}}')
        with self.assertRaises(morphomap.ModelError) as caught:
            morphomap.open(model, out=self.tmp.name)
        pointers = [p for p, _ in caught.exception.diagnostics]
        self.assertIn("/components/grid/params/width", pointers)
        self.assertIn("/components/grid/params/width", str(caught.exception))
        self.check_like_the_command_line(caught.exception, model)

    def test_a_bad_override_is_named_as_the_command_line_names_it(self):
        with self.assertRaises(morphomap.ModelError) as caught:
            morphomap.open(FABRIC, out=self.tmp.name, set={"sense.threshold": -2})
        self.assertEqual([p for p, _ in caught.exception.diagnostics], ["--set sense.threshold"])
        self.check_like_the_command_line(caught.exception, FABRIC, "--set", "sense.threshold=-2")

    def test_a_component_error_names_the_frame_and_the_instance(self):
        model = self.write_model(
            "thrower.json", '{"morphomap": 1, "packs": ["testpack"], "frames": {"first": 0,'
            ' "last": 5}, "components": {"boom": {"type": "testpack.Thrower", "params": {"at": 3}}},'
            ' "lines": {"export": ["boom"]}}')
        run = morphomap.open(model, plugins=[TEST_PACKS], out=self.tmp.name)
        with self.assertRaises(morphomap.RunError) as caught:
            for _ in run.frames():
                pass
        self.assertEqual(caught.exception.frame, 3)
        self.assertEqual(caught.exception.instance, "boom")
        self.assertIn("deliberate failure", str(caught.exception))
        self.assertIsInstance(caught.exception, morphomap.Error)

    def test_unknown_names_say_what_there_is(self):
        run = morphomap.open(FABRIC, out=self.tmp.name)
        with self.assertRaisesRegex(ValueError, "no line 'modifications'.*modification"):
            run.step(line="modifications")
        with self.assertRaisesRegex(KeyError, "no outlet 'pair'"):
            run.outlet("sense", "pair")
        with self.assertRaisesRegex(KeyError, "no component instance 'sensor'"):
            run.outlet("sensor", "pairs")

    def test_frames_past_the_motion_are_refused(self):
        run = morphomap.open(FABRIC, out=self.tmp.name, frames=(0, 500))
        with self.assertRaises(morphomap.FrameRangeError) as caught:
            run.step()
        self.assertIsInstance(caught.exception, ValueError)


if __name__ == "__main__":
    unittest.main()
