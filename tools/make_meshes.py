#!/usr/bin/env python3
"""Writes the household meshes in assets/: a bottle and a mug (OBJ, solids of revolution), a
can, a cereal box, a mug with a handle (OBJ) and a can written as a scan would be (binary STL).

A solid of revolution comes from a closed profile (r, z) in metres that starts and ends on the
axis, so its surface is closed by construction. The scan is a triangle soup (every triangle with
its own three vertices, as STL stores them), its vertices moved by up to 0.3 mm of seeded noise,
its bottom left open and two of its side triangles duplicated (edges that four triangles share):
what the loader has to accept from a real scan.
"""
import math
import os
import random
import struct

SEGMENTS = 24


def lathe(profile, path=None, comment=None):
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
    return verts, faces


def write_obj(path, comment, parts):
    """Writes meshes [(verts, faces 1-based), ...] into one OBJ file, one object each."""
    with open(path, "w") as f:
        f.write("# %s\n# written by tools/make_meshes.py for qtree\n" % comment)
        base = 0
        for n, (verts, faces) in enumerate(parts):
            if len(parts) > 1:
                f.write("o part%d\n" % n)
            for v in verts:
                f.write("v %.5f %.5f %.5f\n" % v)
            for t in faces:
                f.write("f %d %d %d\n" % tuple(base + i for i in t))
            base += len(verts)


def cuboid(sx, sy, sz):
    """A closed box from z = 0 to sz, centred on the axis (1-based faces, outward)."""
    verts = [(x * sx / 2, y * sy / 2, z * sz) for z in (0, 1) for y in (-1, 1) for x in (-1, 1)]
    quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return verts, faces


def handle(radius, thickness, centre_x, z_mid, height):
    """A mug's handle: a half ring of square section beside the body, in the x-z plane."""
    steps = 8
    verts, faces = [], []
    for k in range(steps + 1):
        a = -math.pi / 2 + math.pi * k / steps
        for dr, dy in ((0, -1), (0, 1), (1, 1), (1, -1)):
            r = radius + dr * thickness
            verts.append((centre_x + r * math.cos(a), dy * thickness / 2, z_mid + height / 2 * math.sin(a) * r / radius))
    for k in range(steps):
        for j in range(4):
            a, b = 4 * k + j + 1, 4 * k + (j + 1) % 4 + 1
            c, d = b + 4, a + 4
            faces += [(a, b, c), (a, c, d)]
    faces += [(1, 3, 2), (1, 4, 3), (4 * steps + 1, 4 * steps + 2, 4 * steps + 3), (4 * steps + 1, 4 * steps + 3, 4 * steps + 4)]
    return verts, faces


def write_scan_stl(path, profile, seed):
    """A lathe profile as a scan's binary STL: a triangle soup, seeded noise, the bottom cap left
    out (open) and two side triangles written twice (non-manifold edges)."""
    verts, faces = lathe(profile, None, None)
    rng = random.Random(seed)
    noisy = [(x + rng.uniform(-3e-4, 3e-4), y + rng.uniform(-3e-4, 3e-4), z + rng.uniform(-3e-4, 3e-4))
             for x, y, z in verts]
    soup = [t for t in faces if 1 not in t]  # no bottom cap: open
    soup += soup[SEGMENTS * 2:SEGMENTS * 2 + 2]  # duplicated: edges shared by four triangles
    with open(path, "wb") as f:
        f.write(b"qtree scan-like can (tools/make_meshes.py), metres".ljust(80, b" "))
        f.write(struct.pack("<I", len(soup)))
        for t in soup:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for i in t:
                f.write(struct.pack("<3f", *noisy[i - 1]))
            f.write(struct.pack("<H", 0))


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")
    # bottle: 3.2 cm radius body, shoulder, 1.3 cm neck, 20 cm tall
    bottle = [(0, 0), (0.030, 0), (0.032, 0.005), (0.032, 0.12), (0.026, 0.145), (0.015, 0.165),
              (0.013, 0.19), (0.014, 0.2), (0, 0.2)]
    write_obj(os.path.join(here, "bottle.obj"), "bottle, 6.4 cm wide, 20 cm tall (metres)", [lathe(bottle, None, None)])
    # mug: a thick-walled cup, 4 cm radius, 10 cm tall, 8 mm bottom (solid walls, open top rim)
    mug = [(0, 0), (0.038, 0), (0.04, 0.004), (0.04, 0.1), (0.034, 0.1), (0.034, 0.008),
           (0, 0.008)]
    write_obj(os.path.join(here, "mug.obj"), "mug without handle, 8 cm wide, 10 cm tall (metres)", [lathe(mug, None, None)])
    # a can: 3.3 cm radius, 12 cm tall, rims at both ends
    can = [(0, 0), (0.031, 0), (0.033, 0.004), (0.033, 0.116), (0.031, 0.12), (0, 0.12)]
    write_obj(os.path.join(here, "can.obj"), "can, 6.6 cm wide, 12 cm tall (metres)", [lathe(can, None, None)])
    # a cereal box: 4 cm deep, 9 cm wide, 14 cm tall (taken across its narrow side only)
    write_obj(os.path.join(here, "cereal_box.obj"), "cereal box, 4 x 9 x 14 cm (metres)", [cuboid(0.04, 0.09, 0.14)])
    # a mug with a handle: the body above and a half ring on its +x side
    write_obj(os.path.join(here, "mug_handle.obj"), "mug with a handle, 8 cm wide (11 cm with the handle), 10 cm tall (metres)",
              [lathe(mug, None, None), handle(0.022, 0.008, 0.036, 0.055, 0.07)])
    # the can again, as a scanner writes it
    write_scan_stl(os.path.join(here, "scan_can.stl"), can, seed=7)


if __name__ == "__main__":
    main()
