#!/usr/bin/env python3
"""Writes scene.json: two regular tetrahedra of 4 masses each, soft springs along their edges
(deformable), apexes facing each other along x and joined by one cohesive link. They start drifting
apart while turning about z against each other (A one way, B the other), so the bar they carry
bends (its ends swing down) while the link holds; the link stretches, breaks (frame 12), and from
then on each tetrahedron flies free, turning on. Edge damping is low: the simulator's dampers act on
the whole relative velocity, so stronger ones would stop the turning. Groups "tetrahedra.a" and
"tetrahedra.b" name the two sets of masses for the clusterer."""
import json
import math

EDGE, GAP, MASS = 0.8, 0.4, 0.1
K_EDGE, DAMP_EDGE = 300.0, 0.01
K_BOND, BREAK = 0.5, 0.3  # the cohesive link: elongation past BREAK breaks it
FRAMES, RATE, SUBSTEPS = 48, 24, 40
SPIN_A, SPIN_B = (0.0, 0.0, 0.6), (0.0, 0.0, -0.6)


def tetrahedron(side):
    apex = (side * GAP / 2, 0.0, 0.0)
    h = EDGE * math.sqrt(2.0 / 3.0)
    r = EDGE / math.sqrt(3.0)
    base = [(apex[0] + side * h, r * math.cos(2 * math.pi * i / 3), r * math.sin(2 * math.pi * i / 3)) for i in range(3)]
    return [apex] + base


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def moving(points, velocity, spin):
    c = [sum(p[i] for p in points) / len(points) for i in range(3)]
    out = []
    for p in points:
        w = cross(spin, [p[i] - c[i] for i in range(3)])
        out.append({"position": [round(v, 9) for v in p], "mass": MASS,
                    "velocity": [round(velocity[i] + w[i], 9) for i in range(3)]})
    return out


masses = moving(tetrahedron(-1), (-0.3, 0.0, 0.0), SPIN_A) + \
    moving(tetrahedron(1), (0.3, 0.0, 0.0), SPIN_B)
links = []
for base in (0, 4):
    for p in range(4):
        for q in range(p + 1, 4):
            links.append({"type": "spring_damper", "masses": [base + p, base + q], "stiffness": K_EDGE,
                          "damping": DAMP_EDGE})
links.append({"type": "cohesive", "masses": [0, 4], "stiffness": K_BOND, "damping": 0.0, "break_elongation": BREAK})
scene = {"morphomap_scene": 1, "frames": FRAMES, "frame_rate": RATE, "substeps": SUBSTEPS, "gravity": [0, 0, 0],
         "masses": masses, "links": links, "groups": {"tetrahedra.a": [0, 1, 2, 3], "tetrahedra.b": [4, 5, 6, 7]}}
with open("scene.json", "w") as f:
    json.dump(scene, f, indent=1)
    f.write("\n")
