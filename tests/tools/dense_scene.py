#!/usr/bin/env python3
"""Writes issue 13's dense-mesh stability scene: a closed scan (an OFF mesh, 50k or more
triangles) scaled to stand 2 m tall on a ground that receives but casts no shadow, under
a sphere light of radius a third of its height (0.667 m).
Usage: dense_scene.py IN.off OUT.gltf"""
import base64
import json
import struct
import sys

tokens = []
with open(sys.argv[1]) as f:
    for line in f:
        line = line.split("#", 1)[0].strip()
        if line:
            tokens.extend(line.split())
if not tokens or tokens[0] != "OFF":
    sys.exit("%s: expected a plain OFF file" % sys.argv[1])
nv, nf = int(tokens[1]), int(tokens[2])
values = tokens[4:]
vertices = [tuple(float(c) for c in values[3 * i:3 * i + 3]) for i in range(nv)]
at, triangles = 3 * nv, []
for _ in range(nf):
    n = int(values[at])
    face = [int(i) for i in values[at + 1:at + 1 + n]]
    triangles += [(face[0], face[k], face[k + 1]) for k in range(1, n - 1)]
    at += 1 + n
lo = [min(v[a] for v in vertices) for a in range(3)]
hi = [max(v[a] for v in vertices) for a in range(3)]
scale = 2.0 / (hi[1] - lo[1])
centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
positions = [((v[0] - centre[0]) * scale, (v[1] - lo[1]) * scale, (v[2] - centre[2]) * scale)
             for v in vertices]

blob = bytearray()
views, accessors = [], []


def add(data, target):
    while len(blob) % 4:
        blob.append(0)
    views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
    blob.extend(data)
    return len(views) - 1


def primitive(points, faces):
    flat = [c for p in points for c in p]
    accessors.append({"bufferView": add(struct.pack("<%df" % len(flat), *flat), 34962),
                      "componentType": 5126, "count": len(points), "type": "VEC3",
                      "min": [min(p[a] for p in points) for a in range(3)],
                      "max": [max(p[a] for p in points) for a in range(3)]})
    indices = [i for t in faces for i in t]
    accessors.append({"bufferView": add(struct.pack("<%dI" % len(indices), *indices), 34963),
                      "componentType": 5125, "count": len(indices), "type": "SCALAR"})
    return {"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1, "mode": 4}


ground = [(-6, 0, -6), (6, 0, -6), (6, 0, 6), (-6, 0, 6)]
gltf = {
    "asset": {"version": "2.0", "generator": "wedgebake tests/tools/dense_scene.py"},
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"name": "light", "type": "point", "color": [1, 1, 1], "intensity": 100,
         "extras": {"radius": 2.0 / 3}}]}},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 2]}],
    "nodes": [{"name": "ground", "mesh": 0, "extras": {"castShadows": False}},
              {"name": "scan", "mesh": 1},
              {"name": "light", "translation": [1.6, 4.5, 1.2],
               "extensions": {"KHR_lights_punctual": {"light": 0}}}],
    "meshes": [{"name": "ground", "primitives": [primitive(ground, [(0, 2, 1), (0, 3, 2)])]},
               {"name": "scan", "primitives": [primitive(positions, triangles)]}],
}
gltf["accessors"] = accessors
gltf["bufferViews"] = views
gltf["buffers"] = [{"byteLength": len(blob),
                    "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}]
with open(sys.argv[2], "w") as out:
    json.dump(gltf, out)
