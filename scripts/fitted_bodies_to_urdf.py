#!/usr/bin/env python3
"""Prints the bodies `manipopt inspect --collision --json` fitted to a robot's meshes as URDF
<collision> elements, per link: a sphere as a sphere, a capsule as the cylinder manipopt reads
back as that capsule (radius r, length = its core; docs/collision.md). Paste them into a URDF
to plan with the fitted bodies without the meshes (how the bundled robots were made).

usage: manipopt inspect --robot ROBOT.urdf --q 0,0,... --collision --json \\
         | python3 scripts/fitted_bodies_to_urdf.py
"""
import json
import math
import sys


def rpy(qx, qy, qz, qw):
    """Roll, pitch, yaw (URDF's fixed-axis x-y-z) of a unit quaternion."""
    roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))
    yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return roll, pitch, yaw


inspection = json.loads(sys.stdin.readline())
by_link = {}
for body in inspection["collision_bodies"]:
    by_link.setdefault(body["link"], []).append(body)
for link, bodies in by_link.items():
    print('<!-- %s -->' % link)
    for body in bodies:
        x, y, z = body["position"]
        r, p, w = rpy(*body["quaternion_xyzw"])
        # Sizes rounded up to 0.1 mm and 0.1 mm added: the printed body still covers the
        # fitted one after the pose is rounded to 1 µm and 1 µrad.
        up = lambda v: math.ceil(v * 1e4) / 1e4 + 1e-4
        if body["shape"] == "sphere" or body["length"] < 1e-4:
            # A capsule with next to no core: the sphere round it.
            geometry = '<sphere radius="%.4f"/>' % up(body["radius"] + 0.5 * body["length"])
            r = p = w = 0.0
        else:
            geometry = '<cylinder radius="%.4f" length="%.4f"/>' % (up(body["radius"]), up(body["length"]))
        print('<collision><origin xyz="%.6f %.6f %.6f" rpy="%.6f %.6f %.6f"/>'
              '<geometry>%s</geometry></collision>' % (x, y, z, r, p, w, geometry))
