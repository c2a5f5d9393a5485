#!/usr/bin/env python3
"""Writes scene.json: a cloth of W x H masses (one per quad centre of a W x H quad grid of cell 0.1)
held by its left column and pulled by a heavy right column. The links that cross the band between
columns BAND and BAND + 1 are weak cohesive links whose strength grows from the bottom row up, so
the cloth fails there first and the tear runs upwards until the two pieces separate."""
import json

W, H, SPACING = 20, 14, 0.1
BAND = 9            # the weak band lies between mass columns BAND and BAND + 1
STRONG = 1.0        # break elongation of ordinary links: never reached
K, K_SHEAR, DAMP = 60.0, 12.0, 0.004


def index(c, r):
    return r * W + c


masses = []
for r in range(H):
    for c in range(W):
        m = {"position": [round((c + 0.5) * SPACING, 6), round((r + 0.5) * SPACING, 6), 0.0], "mass": 0.01}
        if c == 0:
            m["fixed"] = True
        if c == W - 1:
            # the pulled edge: heavy, moving right, a little faster at the bottom and lifting
            m["mass"] = 0.5
            m["velocity"] = [round(0.45 + 0.15 * (H - 1 - r) / (H - 1), 6), 0.0, 0.05]
        masses.append(m)


def weak(r):
    # weakest at the bottom row, strongest at the top: the tear starts low and climbs
    return round(0.003 + 0.0015 * r, 6)


links = []


def link(a, b, k, crosses_band, r):
    links.append({"type": "cohesive", "masses": [a, b], "stiffness": k, "damping": DAMP,
                  "break_elongation": weak(r) if crosses_band else STRONG})


for r in range(H):
    for c in range(W):
        if c + 1 < W:
            link(index(c, r), index(c + 1, r), K, c == BAND, r)
        if r + 1 < H:
            link(index(c, r), index(c, r + 1), K, False, r)
        if c + 1 < W and r + 1 < H:
            link(index(c, r), index(c + 1, r + 1), K_SHEAR, c == BAND, r)
            link(index(c + 1, r), index(c, r + 1), K_SHEAR, c == BAND, r)

scene = {"morphomap_scene": 1, "frames": 48, "frame_rate": 24, "substeps": 20, "gravity": [0, 0, 0],
         "masses": masses, "links": links,
         "groups": {"held": [index(0, r) for r in range(H)], "pulled": [index(W - 1, r) for r in range(H)]}}
with open("scene.json", "w") as f:
    json.dump(scene, f, separators=(",", ":"))
    f.write("\n")
