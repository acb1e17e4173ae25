#!/usr/bin/env python3
"""Writes courtyard.gltf, the default meshprep scene (wedgebake data, made by this script).

What it exercises:
- a node hierarchy with translation, rotation (quaternion), scale and a matrix;
- a box whose six faces are split over two primitives (only together are they closed);
- a torus (non-convex silhouettes), an L-shaped prism and a second, instanced box;
- a ground plane with extras.castShadows = false (no shadow mesh);
- two KHR_lights_punctual point lights: "sun" with extras.radius and no range, and
  "lamp" with range 6 m, which leaves the far casters out of its range.
Units are metres, Y is up (glTF 2.0).
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

blob = bytearray()
buffer_views = []
accessors = []


def add_view(data, target):
    while len(blob) % 4:
        blob.append(0)
    buffer_views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
    blob.extend(data)
    return len(buffer_views) - 1


def add_primitive(positions, triangles):
    flat = [c for p in positions for c in p]
    view = add_view(struct.pack("<%df" % len(flat), *flat), 34962)
    accessors.append({"bufferView": view, "componentType": 5126, "count": len(positions), "type": "VEC3",
                      "min": [min(p[a] for p in positions) for a in range(3)],
                      "max": [max(p[a] for p in positions) for a in range(3)]})
    position = len(accessors) - 1
    indices = [i for t in triangles for i in t]
    view = add_view(struct.pack("<%dH" % len(indices), *indices), 34963)
    accessors.append({"bufferView": view, "componentType": 5123, "count": len(indices), "type": "SCALAR"})
    return {"attributes": {"POSITION": position}, "indices": len(accessors) - 1, "mode": 4}


def box(half):
    corners = [((i & 1) * 2 - 1, ((i >> 1) & 1) * 2 - 1, ((i >> 2) & 1) * 2 - 1) for i in range(8)]
    positions = [tuple(c * h for c, h in zip(corner, half)) for corner in corners]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    triangles = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    return positions, triangles


def torus(R, r, nu, nv):
    positions = []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            # Axis along y (up), so the torus lies flat.
            positions.append(((R + r * math.cos(v)) * math.cos(u), r * math.sin(v), -(R + r * math.cos(v)) * math.sin(u)))
    at = lambda i, j: (i % nu) * nv + (j % nv)
    triangles = []
    for i in range(nu):
        for j in range(nv):
            triangles.append((at(i, j), at(i + 1, j), at(i + 1, j + 1)))
            triangles.append((at(i, j), at(i + 1, j + 1), at(i, j + 1)))
    return positions, triangles


def l_prism():
    outline = [(-1, -1), (1, -1), (1, 0), (0, 0), (0, 1), (-1, 1)]
    n = len(outline)
    # The L in the x-z plane (counter-clockwise seen from +y), extruded over y in [0, 1].
    positions = [(x, 0.0, -z) for x, z in outline] + [(x, 1.0, -z) for x, z in outline]
    top = [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5)]
    triangles = [tuple(n + i for i in t) for t in top] + [tuple(reversed(t)) for t in top]
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, j, n + j), (i, n + j, n + i)]
    return positions, triangles


box_positions, box_triangles = box((0.5, 0.5, 0.5))
meshes = [
    {"name": "crate", "primitives": [add_primitive(box_positions, box_triangles[:6]),
                                     add_primitive(box_positions, box_triangles[6:])]},
    {"name": "ring", "primitives": [add_primitive(*torus(1.0, 0.3, 24, 12))]},
    {"name": "wall", "primitives": [add_primitive(*l_prism())]},
    {"name": "ground", "primitives": [add_primitive([(-20, 0, -20), (20, 0, -20), (20, 0, 20), (-20, 0, 20)],
                                                    [(0, 2, 1), (0, 3, 2)])]},
]
half_turn_y = [0, math.sin(math.pi / 8), 0, math.cos(math.pi / 8)]  # 45 degrees about +y
nodes = [
    {"name": "yard", "children": [1, 2, 3, 4, 5], "translation": [0, 0, 0]},
    {"name": "crate", "mesh": 0, "translation": [-2, 0.5, 0], "rotation": half_turn_y},
    {"name": "crate_far", "mesh": 0, "translation": [12, 1.0, -9], "scale": [2, 2, 2]},
    {"name": "ring", "mesh": 1, "translation": [2, 1.2, 1]},
    {"name": "wall", "mesh": 2, "matrix": [1.5, 0, 0, 0, 0, 1.5, 0, 0, 0, 0, 1.5, 0, 0, 0, -3, 1]},
    {"name": "ground", "mesh": 3, "extras": {"castShadows": False}},
    {"name": "sun", "translation": [4, 12, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"name": "lamp", "translation": [0, 3, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
]
gltf = {
    "asset": {"version": "2.0", "generator": "wedgebake data/scenes/make_gltf_scene.py"},
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"name": "sun", "type": "point", "color": [1, 1, 1], "intensity": 800, "extras": {"radius": 0.5}},
        {"name": "lamp", "type": "point", "color": [1, 0.9, 0.8], "intensity": 60, "range": 6.0,
         "extras": {"radius": 0.15}}]}},
    "scene": 0,
    "scenes": [{"nodes": [0, 6, 7]}],
    "nodes": nodes,
    "meshes": meshes,
    "accessors": accessors,
    "bufferViews": buffer_views,
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
with open(os.path.join(HERE, "courtyard.gltf"), "w") as out:
    json.dump(gltf, out, indent=1)
    out.write("\n")
