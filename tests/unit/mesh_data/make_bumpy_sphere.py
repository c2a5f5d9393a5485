#!/usr/bin/env python3
"""Writes bumpy_sphere.obj: a closed, manifold test surface for the voxel solids (issue 26).

A UV sphere of 48 x 32 segments whose radius varies with direction,
r = 1 + 0.18 sin(3 lon) sin(2 lat) + 0.08 cos(5 lat), so it has bumps, saddles and hollows
at several scales; poles are single vertices (triangle fans), the rest quads. Run in this folder.
"""
import math

LON, LAT = 48, 32


def radius(lon, lat):
    return 1.0 + 0.18 * math.sin(3 * lon) * math.sin(2 * lat) + 0.08 * math.cos(5 * lat)


def point(lon, lat):
    r = radius(lon, lat)
    return (r * math.cos(lat) * math.cos(lon), r * math.sin(lat), r * math.cos(lat) * math.sin(lon))


def main():
    vertices = [point(0.0, -math.pi / 2)]
    for j in range(1, LAT):
        lat = -math.pi / 2 + math.pi * j / LAT
        for i in range(LON):
            vertices.append(point(2 * math.pi * i / LON, lat))
    vertices.append(point(0.0, math.pi / 2))
    top = len(vertices)  # 1-based index of the north pole

    def ring(j, i):  # 1-based index of vertex i of ring j (1 .. LAT - 1)
        return 2 + (j - 1) * LON + i % LON

    faces = [(1, ring(1, i + 1), ring(1, i)) for i in range(LON)]
    for j in range(1, LAT - 1):
        for i in range(LON):
            faces.append((ring(j, i), ring(j, i + 1), ring(j + 1, i + 1), ring(j + 1, i)))
    faces += [(top, ring(LAT - 1, i), ring(LAT - 1, i + 1)) for i in range(LON)]
    with open("bumpy_sphere.obj", "w") as out:
        out.write("# bumpy_sphere.obj, written by make_bumpy_sphere.py\n")
        for v in vertices:
            out.write("v %.6f %.6f %.6f\n" % v)
        for f in faces:
            out.write("f " + " ".join(str(k) for k in f) + "\n")


if __name__ == "__main__":
    main()
