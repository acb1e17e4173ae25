#!/usr/bin/env python3
"""Writes the bundled closed occluder meshes (outward-facing, counter-clockwise faces).

cube.obj: the cube [-1, 1]^3 as 6 quads.
l_prism.off: an L-shaped prism (non-convex), the L of side 2 with a 1 x 1 notch,
extruded over z in [-0.25, 0.25]; its top and bottom are triangulated.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

cube_vertices = [(x, y, z) for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)]
# Index = x + 2y + 4z with coordinates mapped -1 -> 0, 1 -> 1.
cube_faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
with open(os.path.join(HERE, "cube.obj"), "w") as out:
    out.write("# cube [-1,1]^3, outward counter-clockwise quads (wedgebake data)\n")
    for v in cube_vertices:
        out.write("v %g %g %g\n" % v)
    for f in cube_faces:
        out.write("f " + " ".join(str(i + 1) for i in f) + "\n")

outline = [(-1, -1), (1, -1), (1, 0), (0, 0), (0, 1), (-1, 1)]  # counter-clockwise
n = len(outline)
vertices = [(x, y, -0.25) for x, y in outline] + [(x, y, 0.25) for x, y in outline]
top = [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5)]  # fan from the convex corner (-1,-1)
faces = [tuple(n + i for i in t) for t in top]
faces += [tuple(reversed(t)) for t in top]
for i in range(n):
    j = (i + 1) % n
    faces.append((i, j, n + j, n + i))
with open(os.path.join(HERE, "l_prism.off"), "w") as out:
    out.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
    for v in vertices:
        out.write("%g %g %g\n" % v)
    for f in faces:
        out.write("%d %s\n" % (len(f), " ".join(map(str, f))))
