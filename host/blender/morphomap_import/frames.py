"""A MorphoMap run folder read without Blender: its frame files (PREFIX_NNNN.obj, written by
core.MeshSequence), what run.json says about them, and each frame's OBJ as flat NumPy arrays in the
layout Mesh.foreach_set takes. No bpy here, so plain Python tests it (tests/blender)."""
import bisect
import json
import os
import re
from collections import OrderedDict

import numpy as np

FRAME_FILE = re.compile(r"^(?P<prefix>.+)_(?P<number>\d+)\.obj$")


class ObjError(ValueError):
    """A line of a frame file that cannot be read, with the file and the line number."""


class Frame:
    """One OBJ file: positions (V, 3), per corner its vertex (from 0) and its UV (C, 2; None when
    the file has no vt), per face its first corner, size and material (an index into materials)."""

    def __init__(self, positions, corners, uvs, face_sizes, face_materials, materials, mtl_colors,
                 mtl_textures=None, vertex_colors=None):
        self.positions = positions
        self.vertex_colors = vertex_colors  # (V, 4) RGBA, or None when no v line has r g b
        self.corners = corners
        self.uvs = uvs
        self.face_sizes = face_sizes
        self.face_starts = (np.cumsum(face_sizes) - face_sizes).astype(np.int32)
        self.face_materials = face_materials
        self.materials = materials
        self.mtl_colors = mtl_colors
        self.mtl_textures = mtl_textures or {}  # {material: image file} from the MTL's map_Kd

    @property
    def nbytes(self):
        arrays = (self.positions, self.corners, self.uvs, self.face_sizes, self.face_starts,
                  self.face_materials, self.vertex_colors)
        return sum(a.nbytes for a in arrays if a is not None)


def _numbers(words, least, most):
    """The numbers after the keyword: `least` of them at least, the rest up to `most` as 0."""
    values = list(map(float, words[1:most + 1]))
    if len(values) < most:
        if len(values) < least:
            raise ValueError("expected %d numbers after '%s'" % (least, words[0]))
        values += [0.0] * (most - len(values))
    return values


def _rest(line):
    """What follows the keyword on the line."""
    return line.split(None, 1)[1].strip()


class _Reader:
    """One OBJ file's lines as they come. Face corners are kept as the file's indices and checked
    and resolved once at the end, in NumPy, rather than corner by corner in Python; so each face
    remembers how many vertices and texture coordinates had been read before it."""

    def __init__(self):
        self.positions, self.texcoords = [], []
        self.colors = {}  # vertex index from 0: (r, g, b), for v lines that have a colour
        self.corner_v, self.corner_t = [], []  # the file's indices; t 0: the corner has none
        self.face_sizes, self.face_materials, self.face_lines = [], [], []
        self.face_v_read, self.face_t_read = [], []
        self.materials, self.material, self.mtllibs = [], 0, []

    def line(self, words, line, number):
        key = words[0]
        if key == "v":
            self.positions.append(_numbers(words, 3, 3))
            if len(words) >= 7:  # v x y z r g b, the vertex colour extension MorphoMap writes
                self.colors[len(self.positions) - 1] = list(map(float, words[4:7]))
        elif key == "vt":
            self.texcoords.append(_numbers(words, 1, 2))
        elif key == "f":
            self.face(words[1:], number)
        elif key == "usemtl" and len(words) > 1:
            name = _rest(line)  # a name may hold spaces
            if name not in self.materials:
                self.materials.append(name)
            self.material = self.materials.index(name)
        elif key == "mtllib" and len(words) > 1:
            self.mtllibs.append(_rest(line))

    def face(self, corners, number):
        if len(corners) < 3:
            raise ValueError("a face needs 3 corners at least")
        for corner in corners:
            v, _, rest = corner.partition("/")
            t = rest.partition("/")[0]
            try:
                self.corner_v.append(int(v))
                self.corner_t.append(int(t) if t else 0)
            except ValueError:
                raise ValueError("face corner '%s': expected v, v/t, v//n or v/t/n" % corner) \
                    from None
        self.face_sizes.append(len(corners))
        self.face_materials.append(self.material)
        self.face_lines.append(number)
        self.face_v_read.append(len(self.positions))
        self.face_t_read.append(len(self.texcoords))

    def resolve(self, raw, read_before, what, path, optional=False):
        """The file's indices (from 1, or negative: counted back from the last element read before
        the face) as indices from 0; an index to nothing raises ObjError with its face's line.
        With `optional`, 0 is a corner without one, given as -1."""
        sizes = np.array(self.face_sizes, dtype=np.int64)
        raw = np.array(raw, dtype=np.int64)
        read = np.repeat(np.array(read_before, dtype=np.int64), sizes)
        index = np.where(raw > 0, raw - 1, read + raw)
        bad = (index < 0) | (index >= read)
        if optional:
            bad &= raw != 0
            index[raw == 0] = -1
        bad = np.flatnonzero(bad)
        if bad.size:
            c = bad[0]
            face = np.searchsorted(np.cumsum(sizes), c, side="right")
            raise ObjError("%s:%d: %s %d does not exist (%d read so far)"
                           % (path, self.face_lines[face], what, raw[c], read[c]))
        return index

    def frame(self, path):
        corners = self.resolve(self.corner_v, self.face_v_read, "vertex", path)
        t = self.resolve(self.corner_t, self.face_t_read, "texture coordinate", path, True)
        uvs = None
        if (t >= 0).any():
            # a corner without vt gets (0, 0), the table's last row: Blender's UV layer has every
            # corner or none
            table = np.array(self.texcoords + [[0.0, 0.0]], dtype=np.float32)
            uvs = table[t]
        colors, textures = {}, {}
        for lib in self.mtllibs:
            lib_path = os.path.join(os.path.dirname(path), lib)
            lib_colors, lib_textures = read_mtl(lib_path)
            colors.update(lib_colors)
            textures.update(lib_textures)
        vertex_colors = None
        if self.colors:  # vertices without a colour are white, as MorphoMap reads them
            vertex_colors = np.ones((len(self.positions), 4), dtype=np.float32)
            vertex_colors[list(self.colors), :3] = list(self.colors.values())
        return Frame(np.array(self.positions, dtype=np.float32).reshape(-1, 3),
                     corners.astype(np.int32), uvs,
                     np.array(self.face_sizes, dtype=np.int32),
                     np.array(self.face_materials, dtype=np.int32), self.materials, colors,
                     textures, vertex_colors)


def read_obj(path):
    """Reads an OBJ frame: v (with r g b when it has them), vt, f (v, v/t, v//n, v/t/n corners),
    usemtl, mtllib. Texture
    coordinates are taken per corner, as MorphoMap writes them (each lip of a torn seam has its
    own); normals, groups and smoothing are not kept. A bad line raises ObjError naming it."""
    reader = _Reader()
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            try:
                reader.line(words, line, number)
            except ValueError as e:
                raise ObjError("%s:%d: %s" % (path, number, e)) from None
    return reader.frame(path)


def read_mtl(path):
    """({material: (r, g, b, a)}, {material: image file}) from an MTL's Kd, d and map_Kd: the
    colours core.MeshSequence writes for faces that have one, and the source's textures (which its
    copy of the library names by absolute path; a relative one is taken from the MTL's folder). A
    missing or unreadable MTL gives none (the faces keep their materials)."""
    colors, textures, name = {}, {}, None
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                words = line.split()
                if len(words) > 1 and words[0] == "newmtl":
                    name = _rest(line)
                    colors[name] = [0.8, 0.8, 0.8, 1.0]
                elif name and len(words) >= 4 and words[0] == "Kd":
                    colors[name][:3] = [float(w) for w in words[1:4]]
                elif name and len(words) == 2 and words[0] == "d":
                    colors[name][3] = float(words[1])
                elif name and len(words) > 1 and words[0] == "map_Kd":
                    textures[name] = os.path.join(os.path.dirname(path), words[-1])
    except (OSError, ValueError):
        return {}, {}
    return {k: tuple(v) for k, v in colors.items()}, textures


class RunFolder:
    """The frame files of one sequence in a run folder. Timeline frame N shows the file numbered
    N - offset, offset being where the run's motion starts in the tool it came from (run.json's
    motion.start_frame: 1 for a Blender cache from frame 1, so the frames land where the cloth
    was); between two files (a run with --frames A:B:S, S > 1) the earlier one is held, and so are
    the first before the run and the last after it."""

    def __init__(self, folder, prefix=""):
        self.folder = os.path.abspath(folder)
        self.run = self._read_run_json()
        sequences = {}
        for name in os.listdir(self.folder):
            match = FRAME_FILE.match(name)
            if match:
                sequences.setdefault(match["prefix"], {})[int(match["number"])] = name
        self.prefix = prefix or self._only_prefix(sequences)
        files = sequences.get(self.prefix, {})
        if self.run:
            # files outside the run's range are left over from another run into the same folder
            low, high = self.run.get("first_frame"), self.run.get("last_frame")
            files = {n: f for n, f in files.items()
                     if (low is None or n >= low) and (high is None or n <= high)}
        if not files:
            raise ValueError("%s: no frame files %s_NNNN.obj" % (self.folder, self.prefix))
        self.files = files
        self.numbers = sorted(files)
        motion = (self.run or {}).get("motion") or {}
        self.offset = int(motion.get("start_frame", 0))
        self.frame_rate = motion.get("frame_rate")  # None: run.json does not say
        self.first, self.last = self.numbers[0] + self.offset, self.numbers[-1] + self.offset

    def _read_run_json(self):
        path = os.path.join(self.folder, "run.json")
        if not os.path.exists(path):
            return None
        with open(path, encoding="utf-8") as f:
            return json.load(f)

    def _only_prefix(self, sequences):
        if len(sequences) == 1:
            return next(iter(sequences))
        if not sequences:
            raise ValueError("%s: no frame files PREFIX_NNNN.obj" % self.folder)
        raise ValueError("%s holds several sequences (%s): choose one with the prefix"
                         % (self.folder, ", ".join(sorted(sequences))))

    @property
    def failure(self):
        """The run's failure as run.json records it (frame, component, message), or None."""
        return (self.run or {}).get("failure")

    def number_for(self, frame):
        """The number of the file that timeline frame `frame` shows."""
        i = bisect.bisect_right(self.numbers, frame - self.offset) - 1
        return self.numbers[max(i, 0)]

    def path_for(self, frame):
        return os.path.join(self.folder, self.files[self.number_for(frame)])


class FrameCache:
    """Parsed frames, least recently used dropped first once they hold more than max_bytes (one is
    always kept). Keyed by the file's modification time and size too, so a run written again into
    the same folder is read again."""

    def __init__(self, max_bytes=256 << 20):
        self.max_bytes = max_bytes
        self._frames = OrderedDict()

    @staticmethod
    def key(path):
        st = os.stat(path)
        return (path, st.st_mtime_ns, st.st_size)

    def get(self, path):
        key = self.key(path)
        frame = self._frames.pop(key, None)
        if frame is None:
            frame = read_obj(path)
        self._frames[key] = frame
        while len(self._frames) > 1 and self.nbytes > self.max_bytes:
            self._frames.popitem(last=False)
        return frame

    @property
    def nbytes(self):
        return sum(f.nbytes for f in self._frames.values())

    def __len__(self):
        return len(self._frames)

    def clear(self):
        self._frames.clear()
