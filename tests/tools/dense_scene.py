#!/usr/bin/env python3
"""Writes issue 13's dense-mesh stability scene: a closed scan (an OFF mesh, 50k or more
triangles) scaled to stand 2 m tall on a ground that receives but casts no shadow, under
a sphere light of radius a third of its height (0.667 m), with the glTF helpers of
data/scenes/make_gltf_scene.py.
Usage: dense_scene.py IN.off OUT.gltf"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "data", "scenes"))
import make_gltf_scene as gltf  # noqa: E402
from off_to_obj import read_off  # noqa: E402

vertices, polygons = read_off(sys.argv[1])
points = [tuple(float(c) for c in v) for v in vertices]
triangles = [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]
if len(points) > 65535:
    sys.exit("%s: more vertices than 16-bit indices hold" % sys.argv[1])
lo = [min(p[a] for p in points) for a in range(3)]
hi = [max(p[a] for p in points) for a in range(3)]
scale = 2.0 / (hi[1] - lo[1])
centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
scan = [((p[0] - centre[0]) * scale, (p[1] - lo[1]) * scale, (p[2] - centre[2]) * scale) for p in points]
meshes, nodes = gltf.casters_over_ground([((scan, triangles), (0, 0, 0))], 6)
nodes.append(gltf.light_node("light", 0, (1.6, 4.5, 1.2)))
gltf.write_gltf(os.path.abspath(sys.argv[2]), nodes, list(range(len(nodes))), meshes,
                [gltf.point_light("light", 2.0 / 3)])
