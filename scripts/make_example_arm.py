#!/usr/bin/env python3
"""Writes the meshes of configs/robots/example_arm_description: a 4-joint arm made of closed
cylinders and boxes, in the three formats robot descriptions ship (binary STL, ASCII STL, OBJ).
The files are committed; rerun this only to change the arm."""
import math
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs", "robots",
                    "example_arm_description", "meshes")
SEGMENTS = 24


def cylinder(radius, start, end, axis):
    """Closed cylinder from start to end along axis 'x', 'y' or 'z' (outward triangles)."""
    a = "xyz".index(axis)
    u, v = (a + 1) % 3, (a + 2) % 3  # (u, v, axis) right-handed: triangles face outwards

    def point(t, angle):
        p = [0.0, 0.0, 0.0]
        p[a] = t
        p[u] = radius * math.cos(angle)
        p[v] = radius * math.sin(angle)
        return tuple(p)

    def centre(t):
        p = [0.0, 0.0, 0.0]
        p[a] = t
        return tuple(p)

    tris = []
    for k in range(SEGMENTS):
        # (k + 1) % SEGMENTS: the last segment closes on the first one's vertices exactly.
        a0, a1 = 2 * math.pi * k / SEGMENTS, 2 * math.pi * ((k + 1) % SEGMENTS) / SEGMENTS
        p0, p1, q0, q1 = point(start, a0), point(start, a1), point(end, a0), point(end, a1)
        tris += [(p0, p1, q1), (p0, q1, q0), (centre(start), p1, p0), (centre(end), q0, q1)]
    return tris


def box(lo, hi):
    v = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return [t for a, b, c, d in faces for t in ((v[a], v[b], v[c]), (v[a], v[c], v[d]))]


def shift(tris, offset):
    return [tuple(tuple(p[k] + offset[k] for k in range(3)) for p in t) for t in tris]


def write_binary_stl(name, tris):
    with open(os.path.join(ROOT, name), "wb") as f:
        f.write(b"example_arm_description, made by scripts/make_example_arm.py".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def write_ascii_stl(name, tris):
    with open(os.path.join(ROOT, name), "w") as f:
        f.write("solid example\n")
        for t in tris:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write("   vertex %.6f %.6f %.6f\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid example\n")


def write_obj(name, tris):
    index, vertices, faces = {}, [], []
    for t in tris:
        face = []
        for p in t:
            key = tuple(round(c, 9) for c in p)
            if key not in index:
                index[key] = len(vertices) + 1
                vertices.append(key)
            face.append(index[key])
        faces.append(face)
    with open(os.path.join(ROOT, name), "w") as f:
        f.write("# example_arm_description, made by scripts/make_example_arm.py\n")
        for p in vertices:
            f.write("v %.6f %.6f %.6f\n" % p)
        for face in faces:
            f.write("f %d %d %d\n" % tuple(face))


os.makedirs(ROOT, exist_ok=True)
# Base plate and shoulder housing (the shoulder joint is 0.1 m up, its axis z).
write_binary_stl("base.stl", cylinder(0.08, 0.0, 0.05, "z"))
write_binary_stl("shoulder.stl", cylinder(0.06, -0.05, 0.08, "z"))
# Upper arm: a housing round the shoulder-lift axis (y) and a tube 0.09 m aside along that
# axis, as on UR arms, to the elbow 0.45 m along x.
write_ascii_stl("upper_arm.stl",
                cylinder(0.06, -0.04, 0.13, "y") + shift(cylinder(0.045, 0.0, 0.45, "x"), (0, 0.09, 0)) +
                shift(cylinder(0.055, -0.04, 0.13, "y"), (0.45, 0, 0)))
# Forearm: a tube to the wrist 0.4 m along x.
write_obj("forearm.obj", cylinder(0.04, 0.0, 0.4, "x"))
# Wrist: a box round the wrist axis (x).
write_binary_stl("wrist.stl", box((-0.04, -0.04, -0.04), (0.08, 0.04, 0.04)))
