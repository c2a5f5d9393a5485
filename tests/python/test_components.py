"""Components written in Python (docs/python.md, "Writing a component in Python"), through the
command line: the python pack's twin of core.PairDistance gives the fabric example's bytes, and a
broken component fails with a located message.

Run by ctest (tests/python/CMakeLists.txt) with MORPHOMAP_TEST_CLI naming the command and
MORPHOMAP_TEST_FABRIC the fabric example's model.
"""
import json
import os
import subprocess
import tempfile
import textwrap
import unittest

CLI = os.environ["MORPHOMAP_TEST_CLI"]
FABRIC = os.environ["MORPHOMAP_TEST_FABRIC"]
FABRIC_PYTHON = os.path.join(os.path.dirname(FABRIC), "python_sensor.model.json")
EXIT_COMPONENT_FAILED = 4


def run(model, out, *args):
    return subprocess.run([CLI, "run", model, "--out", out, "--quiet", *args],
                          capture_output=True, text=True)


def frames_of(run_json):
    """run.json's frames without their times: darts, cells, events."""
    with open(run_json) as f:
        frames = json.load(f)["frames"]
    return [{k: v for k, v in frame.items() if "ms" not in k and "time" not in k}
            for frame in frames]


class Twin(unittest.TestCase):
    """python.PairDistance in place of core.PairDistance: the same frames, byte for byte."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.cpp, cls.python = (os.path.join(cls.tmp.name, n) for n in ("cpp", "python"))
        cls.runs = run(FABRIC, cls.cpp), run(FABRIC_PYTHON, cls.python)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_both_run(self):
        for r in self.runs:
            self.assertEqual(r.returncode, 0, r.stderr)

    def test_same_obj_frames(self):
        names = sorted(n for n in os.listdir(self.cpp) if n.endswith(".obj"))
        self.assertEqual(names, sorted(n for n in os.listdir(self.python) if n.endswith(".obj")))
        self.assertEqual(len(names), 48)
        for name in names:
            with open(os.path.join(self.cpp, name), "rb") as a, \
                    open(os.path.join(self.python, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)

    def test_same_cells_and_events(self):
        cpp = frames_of(os.path.join(self.cpp, "run.json"))
        python = frames_of(os.path.join(self.python, "run.json"))
        self.assertEqual(cpp, python)
        # the cloth tears: the last frame has more vertices than the first
        self.assertNotEqual(cpp[0], cpp[-1])


class NeighbourPairs(unittest.TestCase):
    """The twin's candidate pairs, on clusters of several points (the fabric's have one each)."""

    def test_the_order_of_core(self):
        import importlib.util
        import types
        import numpy as np
        spec = importlib.util.spec_from_file_location("PairDistance", os.path.join(
            os.path.dirname(__file__), "..", "..", "plugins", "python", "components",
            "PairDistance.py"))
        twin = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(twin)
        members = [[0, 1], [2], [], [1, 3, 4], [5]]
        clusters = types.SimpleNamespace(
            point_offsets=np.cumsum([0] + [len(m) for m in members]).astype(np.uint32),
            points=np.array(sum(members, []), np.uint32),
            neighbours=np.array([[0, 1], [0, 3], [1, 2], [3, 4]], np.uint32))
        expected = [(p, q) for a, b in clusters.neighbours for p in members[a] for q in members[b]
                    if p != q]
        self.assertEqual([tuple(p) for p in twin.neighbour_point_pairs(clusters)], expected)
        self.assertEqual(len(expected), 2 + 5 + 3)


class InTheModule(unittest.TestCase):
    """import morphomap runs the Python sensor in its own interpreter: the same frames as core's."""

    def test_same_cells_and_positions_every_frame(self):
        import numpy as np
        import morphomap
        with tempfile.TemporaryDirectory() as tmp:
            cpp = morphomap.open(FABRIC, out=os.path.join(tmp, "cpp"))
            python = morphomap.open(FABRIC_PYTHON, out=os.path.join(tmp, "python"))
            frames = 0
            for a, b in zip(cpp.frames(), python.frames()):
                self.assertEqual(a.cells, b.cells, a.number)
                self.assertTrue(np.array_equal(a.positions, b.positions), a.number)
                self.assertEqual(cpp.outlet("sense", "max_stretch"),
                                 python.outlet("sense", "max_stretch"), a.number)
                self.assertTrue(np.array_equal(cpp.outlet("sense", "pairs"),
                                               python.outlet("sense", "pairs")), a.number)
                frames += 1
        self.assertEqual(frames, 48)


class OutsideTheCall(unittest.TestCase):
    """A ctx kept past its call refuses, rather than show memory the engine has moved on from."""

    def test_a_kept_ctx_refuses(self):
        import builtins
        import morphomap
        source = "import builtins\n\ndef process(ctx):\n    builtins.kept_ctx = ctx\n"
        with tempfile.TemporaryDirectory() as tmp:
            run = morphomap.open(write_probe(tmp, source), plugins=[tmp],
                                 out=os.path.join(tmp, "out"))
            run.step()
            with self.assertRaisesRegex(RuntimeError, "python.Probe: ctx is only valid during "
                                                      "process()"):
                builtins.kept_ctx.params.limit


MODEL = {
    "morphomap": 1,
    "packs": ["core", "python"],
    "frames": {"first": 0, "last": 3, "rate": 24},
    "components": {
        "grid": {"type": "core.QuadGrid", "params": {"width": 4, "height": 4}},
        "probe": {"type": "python.Probe"},
    },
    "lines": {"initial_geometry": ["grid"], "modification": ["probe"]},
}

SPEC = """<component name="Probe" family="sensor">
  <doc>A component of the tests.</doc>
  <param name="limit" type="int" default="2"/>
  <outlet name="pairs" type="point_pairs" doc="pairs"/>
  <state reads="frame"/>
</component>
"""


def write_probe(tmp, source, model=None, spec=SPEC):
    """Probe.xml (`spec`), Probe.py (`source`) and model.json (MODEL or `model`) in `tmp`; the
    model's path."""
    for name, text in ("Probe.xml", spec), ("Probe.py", textwrap.dedent(source)):
        with open(os.path.join(tmp, name), "w") as f:
            f.write(text)
    model_file = os.path.join(tmp, "model.json")
    with open(model_file, "w") as f:
        json.dump(model or MODEL, f)
    return model_file


def run_probe(source, model=None, spec=SPEC):
    """Runs the probe's model with the probe on the plugin path."""
    with tempfile.TemporaryDirectory() as tmp:
        return run(write_probe(tmp, source, model, spec), os.path.join(tmp, "out"), "--plugins",
                   tmp)


class Views(unittest.TestCase):
    """ctx's arrays are the engine's memory: the map's involutions and positions, read in place."""

    def test_the_maps_arrays(self):
        spec = SPEC.replace('<state reads="frame"/>', '<state reads="gmap frame"/>')
        r = run_probe("""
            import numpy as np

            def process(ctx):
                gmap = ctx.gmap
                assert gmap.dimension == 2 and gmap.capacity == 8 * 16, gmap.capacity
                for i in range(3):
                    alpha = gmap.alpha(i)
                    assert alpha.dtype == np.uint32 and not alpha.flags.owndata
                    assert not alpha.flags.writeable
                    assert (alpha[alpha] == np.arange(len(alpha))).all(), i  # an involution
                    assert np.shares_memory(alpha, gmap.alpha(i))  # the same memory, not a copy
                # 24 inner edges of the 4 x 4 grid, 4 darts each sewn along alpha_2
                assert (gmap.alpha(2) != np.arange(gmap.capacity)).sum() == 24 * 4
                positions = gmap.positions
                assert positions.shape == (25, 3) and not positions.flags.writeable
                assert positions[:, 0].max() > 0
                ctx.outlets.pairs = []
            """, spec=spec)
        self.assertEqual(r.returncode, 0, r.stderr)


class Broken(unittest.TestCase):
    """A Python component that is wrong fails the run with the engine's located message."""

    def run_probe(self, source):
        r = run_probe(source)
        self.assertEqual(r.returncode, EXIT_COMPONENT_FAILED, r.stdout + r.stderr)
        return r.stderr

    def test_a_working_probe_runs(self):
        r = run_probe("""
            def process(ctx):
                ctx.outlets.pairs = [[0, 1]]
            """)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_a_module_beside_the_component_is_imported(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "probe_pairs.py"), "w") as f:
                f.write("def first_pair():\n    return [[0, 1]]\n")
            model = write_probe(tmp, """
                import probe_pairs

                def process(ctx):
                    ctx.outlets.pairs = probe_pairs.first_pair()
                """)
            r = run(model, os.path.join(tmp, "out"), "--plugins", tmp)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_the_host_checks_the_spec_as_for_cpp(self):
        probe = {"type": "python.Probe", "params": {"limit": 0.5, "limits": 1}}
        r = run_probe("def process(ctx):\n    pass\n",
                      dict(MODEL, components=dict(MODEL["components"], probe=probe)))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("/components/probe/params/limit:", r.stderr)
        self.assertIn("/components/probe/params/limits:", r.stderr)

    def test_an_outlet_the_spec_does_not_have(self):
        err = self.run_probe("""
            def process(ctx):
                ctx.outlets.pair = [[0, 1]]
            """)
        self.assertIn("frame 0", err)
        self.assertIn("component 'probe' (python.Probe)", err)
        self.assertIn("outlet 'pair', which the spec of python.Probe does not have "
                      "(its outlets: pairs)", err)
        self.assertIn("Probe.py:3, in process", err)

    def test_an_outlet_of_another_type(self):
        err = self.run_probe("""
            def process(ctx):
                ctx.outlets.pairs = [0.5, 1.5]
            """)
        self.assertIn("component 'probe' (python.Probe)", err)
        self.assertIn("outlet 'pairs' is point_pairs (an (N, 2) array of point indices); "
                      "process() gave list", err)

    def test_a_parameter_the_spec_does_not_have(self):
        err = self.run_probe("""
            def process(ctx):
                ctx.outlets.pairs = [[0, ctx.params.limits]]
            """)
        self.assertIn("has no parameter 'limits' (its parameters: limit)", err)

    def test_a_syntax_error_names_the_file_and_line(self):
        err = self.run_probe("""
            import numpy

            def process(ctx)
                pass
            """)
        self.assertIn("component 'probe' (python.Probe) could not be created", err)
        self.assertRegex(err, r"Probe\.py:4: SyntaxError: ")

    def test_process_raising_is_located(self):
        err = self.run_probe("""
            def process(ctx):
                if ctx.frame.current == ctx.params.limit:
                    raise ValueError("the probe broke")
                ctx.outlets.pairs = []
            """)
        self.assertIn("frame 2, line modification, component 'probe' (python.Probe): "
                      "ValueError: the probe broke (", err)
        self.assertIn("Probe.py:4, in process)", err)

    def test_no_process_function(self):
        err = self.run_probe("""
            def proces(ctx):
                pass
            """)
        self.assertIn("Probe.py: has no function process(ctx)", err)

    def test_state_the_spec_does_not_declare(self):
        err = self.run_probe("""
            def process(ctx):
                ctx.gmap.alpha(0)
            """)
        self.assertIn("uses the G-map but its spec declares no access to it", err)


if __name__ == "__main__":
    unittest.main()
