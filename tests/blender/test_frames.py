"""The add-on's reading of a run folder (host/blender/morphomap_import/frames.py), without Blender:
OBJ corners of every form, negative indices, materials, refused lines with their line numbers,
the frame a timeline frame shows, and the bounded cache. Skipped (exit 77) without numpy."""
import importlib.util
import json
import os
import sys
import tempfile
import unittest

try:
    import numpy  # noqa: F401  (frames.py needs it: skip rather than fail without it)
except ImportError:
    print("numpy is not installed for %s: skipped (apt-get install python3-numpy)" % sys.executable)
    sys.exit(77)

# frames.py alone: the package's __init__ imports bpy
spec = importlib.util.spec_from_file_location(
    "frames", os.path.join(os.environ["MORPHOMAP_BLENDER_ADDON_DIR"], "frames.py"))
frames = importlib.util.module_from_spec(spec)
spec.loader.exec_module(frames)

SQUARE = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"


class Folder(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def frames_at(self, *numbers, prefix="cloth"):
        for n in numbers:
            self.write("%s_%04d.obj" % (prefix, n), "v %d 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" % n)


class ReadObj(Folder):
    def test_corner_forms_and_negative_indices(self):
        frame = frames.read_obj(self.write("a.obj", SQUARE + "f 1 2 3\nf 1/1 2/2 3/3 4/4\n"
                                           "f 1//1 3//1 4//1\nf -4/-4/1 -3/-3/1 -2/-2/1\n"))
        self.assertEqual(frame.positions.shape, (4, 3))
        self.assertEqual(frame.face_sizes.tolist(), [3, 4, 3, 3])
        self.assertEqual(frame.face_starts.tolist(), [0, 3, 7, 10])
        self.assertEqual(frame.corners.tolist(), [0, 1, 2, 0, 1, 2, 3, 0, 2, 3, 0, 1, 2])
        # corners without vt get (0, 0); the others their own
        self.assertEqual(frame.uvs.tolist(), [[0, 0]] * 3 + [[0, 0], [1, 0], [1, 1], [0, 1]]
                         + [[0, 0]] * 3 + [[0, 0], [1, 0], [1, 1]])

    def test_vertex_colours_from_v_lines_and_white_for_the_others(self):
        frame = frames.read_obj(self.write("a.obj", "v 0 0 0 0.5 0.25 1\nv 1 0 0\nv 0 1 0 0 1 0\n"
                                           "f 1 2 3\n"))
        self.assertEqual(frame.vertex_colors.tolist(),
                         [[0.5, 0.25, 1, 1], [1, 1, 1, 1], [0, 1, 0, 1]])
        plain = frames.read_obj(self.write("b.obj", "v 0 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"))
        self.assertIsNone(plain.vertex_colors, "a w is not a colour")

    def test_negative_indices_count_what_was_read_before_the_face(self):
        frame = frames.read_obj(self.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                           "v 5 5 5\nf -4 -3 -1\n"))
        self.assertEqual(frame.corners.tolist(), [0, 1, 2, 0, 1, 3])

    def test_no_texture_coordinates_no_uvs(self):
        frame = frames.read_obj(self.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"))
        self.assertIsNone(frame.uvs)
        self.assertEqual(frame.materials, [])

    def test_materials_by_usemtl_with_their_mtl_colours(self):
        self.write("a.mtl", "newmtl color_0\nKd 1 0 0\nnewmtl my red\nKd 0.5 0 0\nd 0.25\n")
        frame = frames.read_obj(self.write("a.obj", "mtllib a.mtl\n" + SQUARE
                                           + "usemtl my red\nf 1 2 3\nusemtl color_0\nf 1 3 4\n"
                                           "usemtl my red\nf 2 3 4\n"))
        self.assertEqual(frame.materials, ["my red", "color_0"])
        self.assertEqual(frame.face_materials.tolist(), [0, 1, 0])
        self.assertEqual(frame.mtl_colors, {"color_0": (1, 0, 0, 1), "my red": (0.5, 0, 0, 0.25)})

    def test_a_missing_mtl_gives_no_colours(self):
        frame = frames.read_obj(self.write("a.obj", "mtllib gone.mtl\n" + SQUARE
                                           + "usemtl x\nf 1 2 3\n"))
        self.assertEqual((frame.materials, frame.mtl_colors), (["x"], {}))

    def test_refused_lines_name_the_file_and_line(self):
        cases = {
            SQUARE + "f 1 2 5\n": ":10: vertex 5 does not exist (4 read so far)",
            SQUARE + "f 1/9 2/1 3/1\n": ":10: texture coordinate 9 does not exist (4 read so far)",
            "v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n": ":2: vertex 2 does not exist (1 read so far)",
            SQUARE + "f 1 2\n": ":10: a face needs 3 corners at least",
            SQUARE + "f 1 2 x/1\n": ":10: face corner 'x/1': expected v, v/t, v//n or v/t/n",
            SQUARE + "f 0 1 2\n": ":10: vertex 0 does not exist",
            "v 0 0\n": ":1: expected 3 numbers after 'v'",
            "v 0 zero 0\n": ":1: could not convert",
        }
        for text, message in cases.items():
            path = self.write("bad.obj", text)
            with self.assertRaises(frames.ObjError) as caught:
                frames.read_obj(path)
            self.assertIn(path + message, str(caught.exception))


class RunFolderTest(Folder):
    def test_timeline_frame_n_shows_file_n_and_holds_between_and_outside(self):
        self.frames_at(2, 4, 6)
        run = frames.RunFolder(self.dir)
        self.assertEqual((run.prefix, run.first, run.last, run.numbers), ("cloth", 2, 6, [2, 4, 6]))
        shown = [run.number_for(f) for f in range(0, 9)]
        self.assertEqual(shown, [2, 2, 2, 2, 4, 4, 6, 6, 6])
        self.assertEqual(run.path_for(5), os.path.join(self.dir, "cloth_0004.obj"))

    def test_run_json_range_leaves_out_another_runs_files(self):
        self.frames_at(0, 1, 2, 3, 9)
        self.write("run.json", json.dumps({"first_frame": 1, "last_frame": 3, "frame_step": 1,
                                           "status": "ok"}))
        run = frames.RunFolder(self.dir)
        self.assertEqual(run.numbers, [1, 2, 3])
        self.assertIsNone(run.failure)

    def test_the_motions_start_frame_moves_the_files_on_the_timeline(self):
        self.frames_at(0, 1, 2)
        self.write("run.json", json.dumps({"first_frame": 0, "last_frame": 2, "status": "ok",
                                           "motion": {"frame_rate": 25, "start_frame": 1}}))
        run = frames.RunFolder(self.dir)
        self.assertEqual((run.first, run.last, run.frame_rate), (1, 3, 25))
        self.assertEqual([run.number_for(f) for f in range(0, 5)], [0, 0, 1, 2, 2])

    def test_a_failed_run_is_read_to_its_last_written_frame(self):
        self.frames_at(0, 1)
        failure = {"frame": 2, "component": "tear", "message": "boom"}
        self.write("run.json", json.dumps({"first_frame": 0, "last_frame": 9, "status": "failed",
                                           "failure": failure}))
        run = frames.RunFolder(self.dir)
        self.assertEqual((run.first, run.last, run.failure), (0, 1, failure))

    def test_several_sequences_need_a_prefix(self):
        self.frames_at(0, 1)
        self.frames_at(0, prefix="shell")
        with self.assertRaisesRegex(ValueError, r"several sequences \(cloth, shell\)"):
            frames.RunFolder(self.dir)
        self.assertEqual(frames.RunFolder(self.dir, "shell").numbers, [0])
        with self.assertRaisesRegex(ValueError, "no frame files other_NNNN.obj"):
            frames.RunFolder(self.dir, "other")

    def test_a_folder_without_frames_is_refused(self):
        self.write("notes.obj", "")
        with self.assertRaisesRegex(ValueError, "no frame files PREFIX_NNNN.obj"):
            frames.RunFolder(self.dir)


class FrameCacheTest(Folder):
    def test_bounded_by_bytes_least_recently_used_first(self):
        self.frames_at(0, 1, 2)
        paths = [os.path.join(self.dir, "cloth_%04d.obj" % n) for n in range(3)]
        one = frames.read_obj(paths[0]).nbytes
        cache = frames.FrameCache(max_bytes=2 * one)
        first = cache.get(paths[0])
        cache.get(paths[1])
        self.assertIs(cache.get(paths[0]), first)  # kept, and now the most recently used
        cache.get(paths[2])                        # drops frame 1, not frame 0
        self.assertEqual(len(cache), 2)
        self.assertIs(cache.get(paths[0]), first)
        self.assertLessEqual(cache.nbytes, 2 * one)
        tiny = frames.FrameCache(max_bytes=1)      # keeps the frame it returns all the same
        tiny.get(paths[0])
        self.assertEqual(len(tiny), 1)

    def test_a_file_written_again_is_read_again(self):
        self.frames_at(0)
        path = os.path.join(self.dir, "cloth_0000.obj")
        cache = frames.FrameCache()
        self.assertEqual(cache.get(path).positions[0, 0], 0)
        with open(path, "w") as f:
            f.write("v 7 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n")
        os.utime(path, ns=(1, 1))  # another time, whatever the clock's resolution
        self.assertEqual(cache.get(path).positions[0, 0], 7)


if __name__ == "__main__":
    unittest.main()
