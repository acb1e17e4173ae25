#!/usr/bin/env python3
"""Writes a scene of closed scans (OFF meshes) standing on a ground that receives but casts
no shadow, under one or two sphere lights, with the glTF helpers of
data/scenes/make_gltf_scene.py. Each scan is scaled to stand HEIGHT metres tall; several
stand in a row along x, 1 m apart, as the parts of one multi-part export would.
- The dense-mesh stability scene: the armadillo, 2 m tall, one light of radius a
  third of its height (0.667 m) at (1.6, 4.5, 1.2).
- The shadow-LOD scenes: the dragon, the lion, the elephant and a multi-part export,
  each under one or two lights.
- The dense growth scene of `make bench`: COPIES of the scans on a square grid, each copy
  its own node and mesh, so that the growth chart's prefixes of casters pass 100k wedges.
Usage: scan_scene.py IN.off [IN.off ...] OUT.gltf [--height H] [--light-radius R]
       [--lights 1|2] [--copies N]"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "data", "scenes"))
import make_gltf_scene as gltf  # noqa: E402
from off_to_obj import read_off  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("files", nargs="+")
parser.add_argument("--height", type=float, default=2.0)
parser.add_argument("--light-radius", type=float, default=2.0 / 3)
parser.add_argument("--lights", type=int, choices=(1, 2), default=1)
parser.add_argument("--copies", type=int, default=1)
args = parser.parse_args()
*inputs, output = args.files


def standing_scan(path):
    """The scan's points scaled to the height, centred in x and z, on y = 0."""
    vertices, polygons = read_off(path)
    points = [tuple(float(c) for c in v) for v in vertices]
    triangles = [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]
    if len(points) > 65535:
        sys.exit("%s: more vertices than 16-bit indices hold" % path)
    lo = [min(p[a] for p in points) for a in range(3)]
    hi = [max(p[a] for p in points) for a in range(3)]
    scale = args.height / (hi[1] - lo[1])
    centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
    scan = [((p[0] - centre[0]) * scale, (p[1] - lo[1]) * scale, (p[2] - centre[2]) * scale)
            for p in points]
    width = (hi[0] - lo[0]) * scale
    return (scan, triangles), width


scans = [standing_scan(path) for path in inputs]
row = sum(width for _, width in scans) + (len(scans) - 1)
placed, x = [], -row / 2
for mesh, width in scans:
    placed.append((mesh, x + width / 2))
    x += width + 1
# Copies on a square grid of rows, row + 1 m apart in x and 3 m in z.
side = math.ceil(math.sqrt(args.copies))
casters = []
for copy in range(args.copies):
    dx = (copy % side - (side - 1) / 2) * (row + 1)
    dz = (copy // side - (side - 1) / 2) * 3
    casters.extend((mesh, (x + dx, 0, dz)) for mesh, x in placed)
extent = max(6, row, side * (row + 1) / 2 + 2, side * 1.5 + 2)
meshes, nodes = gltf.casters_over_ground(casters, extent)
nodes.append(gltf.light_node("light", 0, (1.6, 4.5, 1.2)))
lights = [gltf.point_light("light", args.light_radius)]
if args.lights == 2:
    nodes.append(gltf.light_node("light2", 1, (-2.5, 3.5, -1.5)))
    lights.append(gltf.point_light("light2", args.light_radius))
gltf.write_gltf(os.path.abspath(output), nodes, list(range(len(nodes))), meshes, lights)
