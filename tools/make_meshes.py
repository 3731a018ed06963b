#!/usr/bin/env python3
"""Writes the small closed meshes in assets/ (a bottle and a mug) as OBJ files.

Each is a solid of revolution about z, from a closed profile (r, z) in metres, so the surface is
closed (watertight) by construction: the profile starts and ends on the axis.
"""
import math
import os

SEGMENTS = 24


def lathe(profile, path, comment):
    """Revolves profile [(r, z), ...] with r = 0 at both ends into a closed triangle mesh."""
    inner = profile[1:-1]
    verts = [(0.0, 0.0, profile[0][1])]
    for r, z in inner:
        for k in range(SEGMENTS):
            a = 2 * math.pi * k / SEGMENTS
            verts.append((r * math.cos(a), r * math.sin(a), z))
    verts.append((0.0, 0.0, profile[-1][1]))
    top = len(verts)  # 1-based index of the last vertex
    ring = lambda i, k: 2 + i * SEGMENTS + (k % SEGMENTS)
    faces = []
    for k in range(SEGMENTS):
        faces.append((1, ring(0, k + 1), ring(0, k)))
    for i in range(len(inner) - 1):
        for k in range(SEGMENTS):
            a, b = ring(i, k), ring(i, k + 1)
            c, d = ring(i + 1, k + 1), ring(i + 1, k)
            faces.append((a, b, c))
            faces.append((a, c, d))
    last = len(inner) - 1
    for k in range(SEGMENTS):
        faces.append((top, ring(last, k), ring(last, k + 1)))
    with open(path, "w") as f:
        f.write("# %s\n# written by tools/make_meshes.py for qtree\n" % comment)
        for v in verts:
            f.write("v %.5f %.5f %.5f\n" % v)
        for t in faces:
            f.write("f %d %d %d\n" % t)


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")
    # bottle: 3.2 cm radius body, shoulder, 1.3 cm neck, 20 cm tall
    bottle = [(0, 0), (0.030, 0), (0.032, 0.005), (0.032, 0.12), (0.026, 0.145), (0.015, 0.165),
              (0.013, 0.19), (0.014, 0.2), (0, 0.2)]
    lathe(bottle, os.path.join(here, "bottle.obj"), "bottle, 6.4 cm wide, 20 cm tall (metres)")
    # mug: a thick-walled cup, 4 cm radius, 10 cm tall, 8 mm bottom (solid walls, open top rim)
    mug = [(0, 0), (0.038, 0), (0.04, 0.004), (0.04, 0.1), (0.034, 0.1), (0.034, 0.008),
           (0, 0.008)]
    lathe(mug, os.path.join(here, "mug.obj"), "mug without handle, 8 cm wide, 10 cm tall (metres)")


if __name__ == "__main__":
    main()
