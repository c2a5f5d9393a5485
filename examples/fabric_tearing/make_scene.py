#!/usr/bin/env python3
"""Writes the cloth scenes of the fabric_tearing models, one JSON file each, in this folder.

Every scene is a cloth of W x H masses, one per quad centre of a W x H quad grid of cell 0.1 (the
grid the models build), joined by structural and shear cohesive links, held by its left column
and pulled by a heavy right column. Ordinary links break only past STRONG (never reached); a
scene's weak links, which break first, say where the fabric fails. The models never read the
break log: they sense the motion.

  scene.json            a weak band between columns 9 and 10, weakest at the bottom: the tear
                        climbs it until the cloth is in two pieces
  two_tears.scene.json  a short weak line in the middle rows (a smooth tear opens there and runs
                        both ways) and two shorter ones on other columns from the bottom and top
                        borders (tears coming in from the sides); strong cloth between them
  micro_tears.scene.json  a frailty zone over mass columns 8 .. 14 with scattered weak links
                        around a weakest central line: a central tear and micro tears beside it
  serrations.scene.json a finer cloth whose tear path wanders over the column lines 17 .. 21,
                        row by row: a tear with fine serrations and loose threads (ravel)

Run it in this folder after editing it: python3 make_scene.py
"""
import json
import random

SPACING = 0.1
STRONG = 1.0  # break elongation of ordinary links: never reached


def cloth_scene(w, h, k, k_shear, damp, pull, breaks, frames=48, pulled_mass=0.5):
    """A held-left, pulled-right cloth. pull(r) is the initial x speed of the pulled mass of row r;
    breaks(kind, c, r) the break elongation of the link of that kind ("right", "up", "diag",
    "anti") starting at mass (c, r)."""

    def index(c, r):
        return r * w + c

    masses = []
    for r in range(h):
        for c in range(w):
            m = {"position": [round((c + 0.5) * SPACING, 6), round((r + 0.5) * SPACING, 6), 0.0], "mass": 0.01}
            if c == 0:
                m["fixed"] = True
            if c == w - 1:
                # the pulled edge: heavy, moving right and lifting a little
                m["mass"] = pulled_mass
                m["velocity"] = [round(pull(r), 6), 0.0, 0.05]
            masses.append(m)

    links = []

    def link(a, b, stiffness, kind, c, r):
        links.append({"type": "cohesive", "masses": [a, b], "stiffness": stiffness, "damping": damp,
                      "break_elongation": breaks(kind, c, r)})

    for r in range(h):
        for c in range(w):
            if c + 1 < w:
                link(index(c, r), index(c + 1, r), k, "right", c, r)
            if r + 1 < h:
                link(index(c, r), index(c, r + 1), k, "up", c, r)
            if c + 1 < w and r + 1 < h:
                link(index(c, r), index(c + 1, r + 1), k_shear, "diag", c, r)
                link(index(c + 1, r), index(c, r + 1), k_shear, "anti", c, r)

    return {"morphomap_scene": 1, "frames": frames, "frame_rate": 24, "substeps": 20, "gravity": [0, 0, 0],
            "masses": masses, "links": links,
            "groups": {"held": [index(0, r) for r in range(h)], "pulled": [index(w - 1, r) for r in range(h)]}}


def crosses(kind, c, column):
    """Whether the link of `kind` from mass column c crosses the line between columns `column` and
    `column` + 1."""
    return kind != "up" and c == column


def hole_to_fracture():
    w, h, band = 20, 14, 9

    def breaks(kind, c, r):
        # weakest at the bottom row, strongest at the top: the tear starts low and climbs
        return round(0.003 + 0.0015 * r, 6) if crosses(kind, c, band) else STRONG

    return cloth_scene(w, h, 60.0, 12.0, 0.004, lambda r: 0.45 + 0.15 * (h - 1 - r) / (h - 1), breaks)


def two_tears():
    w, h = 24, 16

    def breaks(kind, c, r):
        # the middle: weakest at the centre rows, so a smooth tear opens there and runs both ways
        if crosses(kind, c, 11) and 5 <= r <= 10:
            return round(0.0025 + 0.0005 * abs(2 * r - 15), 6)
        # the sides: short weak stretches from the bottom and top borders, off the middle line
        if crosses(kind, c, 5) and r <= 2:
            return round(0.005 + 0.0005 * r, 6)
        if crosses(kind, c, 17) and r >= h - 3:
            return round(0.005 + 0.0005 * (h - 1 - r), 6)
        return STRONG

    return cloth_scene(w, h, 60.0, 12.0, 0.004, lambda r: 0.35, breaks)


def micro_tears():
    w, h = 24, 16
    # a frailty zone over mass columns 8 .. 14: about half its links are weak, each by its own
    # (seeded) amount; the column line 11 | 12 is the weakest, most of all in the middle rows
    rng = random.Random(1)
    flaw = {}
    for r in range(h):
        for c in range(8, 15):
            for kind in ("right", "up", "diag", "anti"):
                flaw[(kind, c, r)] = rng.random()

    def breaks(kind, c, r):
        if crosses(kind, c, 11):
            return round(0.003 + 0.0005 * abs(2 * r - 15), 6)
        u = flaw.get((kind, c, r), 1.0)
        return round(0.0045 + 0.008 * u, 6) if u < 0.5 else STRONG

    return cloth_scene(w, h, 60.0, 12.0, 0.004, lambda r: 0.4, breaks)


def serrations():
    w, h = 40, 28
    # the tear path: a random walk of the column line it crosses, one step per row, within 17 .. 21
    rng = random.Random(3)
    path = [19]
    for _ in range(1, h):
        path.append(min(21, max(17, path[-1] + rng.choice((-1, 0, 1)))))
    base = 0.004
    weak = {}
    for r in range(h):
        for kind in ("right", "diag", "anti"):
            weak[(kind, path[r], r)] = base
        if r + 1 < h:
            # where the path changes column, the links across the step are weak too: a serration
            lo, hi = sorted((path[r], path[r + 1]))
            for c in range(lo + 1, hi + 1):
                weak[("up", c, r)] = base
            # ravel: beside the path, a thread of cloth cut loose on one more side
            if rng.random() < 0.4:
                weak[("up", path[r] + rng.choice((0, 1)), r)] = base * 1.3

    def breaks(kind, c, r):
        v = weak.get((kind, c, r))
        # every third row a little stronger, so the tear advances in fits and starts
        return STRONG if v is None else round(v * (1.0 + 0.3 * (r % 3)), 6)

    return cloth_scene(w, h, 60.0, 12.0, 0.004, lambda r: 0.6, breaks)


def write(name, scene):
    with open(name, "w") as f:
        json.dump(scene, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    write("scene.json", hole_to_fracture())
    write("two_tears.scene.json", two_tears())
    write("micro_tears.scene.json", micro_tears())
    write("serrations.scene.json", serrations())
