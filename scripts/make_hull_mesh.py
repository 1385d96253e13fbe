#!/usr/bin/env python3
"""Writes assets/hull/raked_barge.obj: a 40 m x 16 m x 5 m barge with raked bow and stern.

Hull frame (as every HeaveSim hull): origin at the keel, midship, on the centreline;
x to the bow, y to port, z up; metres. The side profile (x, z) is extruded across the
beam; faces are wound counter-clockwise seen from outside. Run from the repo root:
    python3 scripts/make_hull_mesh.py
"""

profile = [(-17.0, 0.0), (15.0, 0.0), (20.0, 3.0), (20.0, 5.0), (-20.0, 5.0), (-20.0, 2.5)]
half_beam = 8.0

vertices = [(x, half_beam, z) for x, z in profile] + [(x, -half_beam, z) for x, z in profile]
n = len(profile)
faces = []
# the port side (y = +8) seen from +y: the profile runs clockwise in (x, z) as listed
# when viewed from +y, so fan it in reverse for outward normals
for i in range(1, n - 1):
    faces.append((0, i + 1, i))
# starboard side (y = -8)
for i in range(1, n - 1):
    faces.append((n, n + i, n + i + 1))
# the strips between consecutive profile points: bottom, rakes, ends and deck
for i in range(n):
    j = (i + 1) % n
    faces.append((i, j, n + j))
    faces.append((i, n + j, n + i))

with open("assets/hull/raked_barge.obj", "w") as out:
    out.write("# raked barge, 40 x 16 x 5 m; made by scripts/make_hull_mesh.py\n")
    for v in vertices:
        out.write("v %.3f %.3f %.3f\n" % v)
    for f in faces:
        out.write("f %d %d %d\n" % tuple(k + 1 for k in f))
