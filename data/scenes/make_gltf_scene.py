#!/usr/bin/env python3
"""Writes courtyard.gltf, the default meshprep scene, and the viewer's stability scenes
stability_*.gltf (wedgebake data, made by this script).

What it exercises:
- a node hierarchy with translation, rotation (quaternion), scale and a matrix;
- a box whose six faces are split over two primitives (only together are they closed);
- a torus (non-convex silhouettes), an L-shaped prism and a second, instanced box;
- a ground plane with extras.castShadows = false (no shadow mesh);
- two KHR_lights_punctual point lights: "sun" with extras.radius and no range, and
  "lamp" with range 6 m, which leaves the far casters out of its range.
Units are metres, Y is up (glTF 2.0).

The stability scenes each put one known hard case in front of the
viewer, over a ground plane that receives shadows:
- stability_light_inside.gltf: the light's sphere cuts into a box (the light touches and
  enters the caster);
- stability_grazing.gltf: the light lies in the plane of a box's top face;
- stability_overlap.gltf: two boxes whose penumbrae overlap (the additive rule's
  over-darkening);
- stability_nonconvex.gltf: an L-shaped prism, whose silhouette loop is not convex;
- stability_tiny_light.gltf and stability_huge_light.gltf: radius 0.005 m and 2.5 m;
- stability_far.gltf: a caster and its shadow 300 m out on a 4 km ground, where depth
  values crowd towards the (infinite) far plane.

Planar lights (docs/scenes.md section 9; an Empty node whose extras.wedgeLight is a
rectangle, emitting towards its local -Z):
- courtyard_softbox.gltf: the courtyard lit by the sun and by a textured softbox
  (softbox.png, a copy of data/textures/softbox.png beside the scene, since a light's
  texture must lie in the glTF's folder) tilted 20 degrees over the yard;
- stability_rect_edge_on.gltf: a panel standing upright beside a box, so the ground in
  front of it sees it edge-on and the ground behind it lies on its unlit side;
- stability_rect_behind.gltf: a panel tilted 60 degrees over a box, its plane cutting the
  ground, which it lights on one side only;
- stability_rect_crossing.gltf: a tall box that passes through the panel's plane.

colonnade.gltf is the overlap-heavy scene: two rows of pillars under a lintel and a
stack of crates beside them, under a 0.9 m light, so that penumbrae of different casters
overlap almost everywhere on the ground (the additive rule's worst case, wedge-fused's
case).

growth.gltf is the scene of `wedgeview bench --growth`: a grid of 8 x 8 convex casters,
boxes and UV spheres in turn, under two lights; the bench renders its first 1, 2, 4 ...
casters to chart frame time against wedge count (thesis 4.5).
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


def reset():
    """Starts a new scene's buffer."""
    blob.clear()
    buffer_views.clear()
    accessors.clear()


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


def uv_sphere(radius, rings, segments):
    positions = [(0.0, radius, 0.0)]
    for i in range(1, rings):
        theta = math.pi * i / rings
        for j in range(segments):
            phi = 2 * math.pi * j / segments
            positions.append((radius * math.sin(theta) * math.cos(phi), radius * math.cos(theta),
                              -radius * math.sin(theta) * math.sin(phi)))
    positions.append((0.0, -radius, 0.0))
    bottom = len(positions) - 1
    ring = lambda i, j: 1 + (i - 1) * segments + (j % segments)
    triangles = [(0, ring(1, j), ring(1, j + 1)) for j in range(segments)]
    for i in range(1, rings - 1):
        for j in range(segments):
            triangles += [(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)),
                          (ring(i, j), ring(i + 1, j + 1), ring(i, j + 1))]
    triangles += [(ring(rings - 1, j), bottom, ring(rings - 1, j + 1)) for j in range(segments)]
    return positions, triangles


def growth():
    reset()
    meshes = [ground_mesh(), {"name": "box", "primitives": [add_primitive(*box((0.5, 0.5, 0.5)))]},
              {"name": "ball", "primitives": [add_primitive(*uv_sphere(0.6, 8, 16))]}]
    nodes = [{"name": "ground", "mesh": 0, "extras": {"castShadows": False}}]
    # Spiral order from the centre outwards, so every prefix of the casters stays in view.
    cells = sorted(((i, j) for i in range(8) for j in range(8)),
                   key=lambda c: ((c[0] - 3.5) ** 2 + (c[1] - 3.5) ** 2, c))
    for k, (i, j) in enumerate(cells):
        nodes.append({"name": "caster%d" % k, "mesh": 1 + k % 2,
                      "translation": [(i - 3.5) * 2.5, 0.9, (j - 3.5) * 2.5]})
    nodes.append(light_node("sun", 0, (3, 14, 4)))
    nodes.append(light_node("lamp", 1, (-2, 5, -1)))
    write_gltf("growth.gltf", nodes, list(range(len(nodes))), meshes,
               [point_light("sun", 0.6), point_light("lamp", 0.3)])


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


def colonnade():
    pillars = [(box((0.15, 1.1, 0.15)), (x, 1.1, z)) for x in (-1.6, -0.8, 0.0, 0.8, 1.6)
               for z in (-0.7, 0.7)]
    lintels = [(box((2.0, 0.12, 0.2)), (0.0, 2.32, z)) for z in (-0.7, 0.7)]
    crates = [(box((0.4, 0.4, 0.4)), (2.9, 0.4, 0.3)), (box((0.3, 0.3, 0.3)), (3.0, 1.1, 0.4)),
              (box((0.35, 0.35, 0.35)), (2.5, 0.35, 1.2)), (box((0.25, 0.25, 0.25)), (2.7, 0.95, 1.0))]
    meshes, nodes = casters_over_ground(pillars + lintels + crates, 20)
    nodes.append(light_node("light", 0, (1.2, 4.2, 1.6)))
    write_gltf("colonnade.gltf", nodes, list(range(len(nodes))), meshes, [point_light("light", 0.9)])


def write_gltf(name, nodes, roots, meshes, lights):
    gltf = {"asset": {"version": "2.0", "generator": "wedgebake data/scenes/make_gltf_scene.py"}}
    if lights:
        gltf["extensionsUsed"] = ["KHR_lights_punctual"]
        gltf["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
    gltf.update({
        "scene": 0,
        "scenes": [{"nodes": roots}],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": buffer_views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    })
    with open(os.path.join(HERE, name), "w") as out:
        json.dump(gltf, out, indent=1)
        out.write("\n")


def ground_mesh(half=20):
    return {"name": "ground", "primitives": [add_primitive([(-half, 0, -half), (half, 0, -half), (half, 0, half),
                                                           (-half, 0, half)], [(0, 2, 1), (0, 3, 2)])]}


def light_node(name, index, position):
    return {"name": name, "translation": list(position), "extensions": {"KHR_lights_punctual": {"light": index}}}


def point_light(name, radius, range_m=None):
    light = {"name": name, "type": "point", "color": [1, 1, 1], "intensity": 100, "extras": {"radius": radius}}
    if range_m:
        light["range"] = range_m
    return light


def rect_light_node(name, position, size, tilt_degrees, texture=None, range_m=None):
    """An Empty carrying a rectangle light: local X = world x, local Y turned from -z
    towards +y by the tilt, so it emits down at tilt 0 and sideways (-z) at 90 degrees."""
    a = math.radians(tilt_degrees)
    u, v = (1, 0, 0), (0, math.sin(a), -math.cos(a))
    w = (0, math.cos(a), math.sin(a))  # u x v: the light's local +Z, away from where it emits
    light = {"shape": "rect", "size": list(size)}
    if texture:
        light["texture"] = texture
    if range_m:
        light["range"] = range_m
    matrix = [*u, 0, *[round(c, 12) for c in v], 0, *[round(c, 12) for c in w], 0, *position, 1]
    return {"name": name, "matrix": matrix, "extras": {"wedgeLight": light}}


def casters_over_ground(casters, ground_half):
    """A new scene's meshes and nodes: the ground, then casters (mesh, translation)."""
    reset()
    meshes = [ground_mesh(ground_half)]
    nodes = [{"name": "ground", "mesh": 0, "extras": {"castShadows": False}}]
    for i, (mesh, translation) in enumerate(casters):
        meshes.append({"name": "caster%d" % i, "primitives": [add_primitive(*mesh)]})
        nodes.append({"name": "caster%d" % i, "mesh": len(meshes) - 1, "translation": list(translation)})
    return meshes, nodes


def rect_stability_scene(name, casters, light_node_args, ground_half=20):
    """Casters (mesh, translation) over a ground, lit by one rectangle light."""
    meshes, nodes = casters_over_ground(casters, ground_half)
    nodes.append(rect_light_node("panel", *light_node_args))
    write_gltf(name, nodes, list(range(len(nodes))), meshes, [])


def stability_scene(name, casters, light_position, radius, ground_half=20):
    """One or more casters (mesh, translation) over a ground, lit by one point light."""
    meshes, nodes = casters_over_ground(casters, ground_half)
    nodes.append(light_node("light", 0, light_position))
    write_gltf(name, nodes, list(range(len(nodes))), meshes, [point_light("light", radius)])


def courtyard(name="courtyard.gltf", softbox=False):
    reset()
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
    sun = {"name": "sun", "type": "point", "color": [1, 1, 1], "intensity": 800, "extras": {"radius": 0.5}}
    if softbox:
        nodes[7] = rect_light_node("softbox", (0.5, 3.5, 1.0), (1.6, 1.0), 20, "softbox.png", 12.0)
        write_gltf(name, nodes, [0, 6, 7], meshes, [sun])
        return
    write_gltf(name, nodes, [0, 6, 7], meshes,
               [sun, {"name": "lamp", "type": "point", "color": [1, 0.9, 0.8], "intensity": 60, "range": 6.0,
                      "extras": {"radius": 0.15}}])


def main():
    courtyard()
    courtyard("courtyard_softbox.gltf", softbox=True)
    unit_box = box((0.5, 0.5, 0.5))
    stability_scene("stability_light_inside.gltf", [(unit_box, (0, 1.0, 0))], (0, 1.9, 0), 0.6)
    stability_scene("stability_grazing.gltf", [(unit_box, (0, 1.0, 0))], (3, 1.5, 0.2), 0.3)
    stability_scene("stability_overlap.gltf", [(unit_box, (-0.45, 1.2, 0)), (unit_box, (0.45, 1.5, 0.3))], (0.2, 4, 0.1), 0.8)
    stability_scene("stability_nonconvex.gltf", [(l_prism(), (0, 0.8, 0))], (0.4, 4, 0.6), 0.5)
    stability_scene("stability_tiny_light.gltf", [(unit_box, (0, 1.0, 0))], (1, 4, 0.3), 0.005)
    stability_scene("stability_huge_light.gltf", [(unit_box, (0, 1.0, 0))], (1, 6, 0.3), 2.5)
    stability_scene("stability_far.gltf", [(box((2, 2, 2)), (0, 2.0, -300))], (3, 12, -296), 1.0, ground_half=2000)
    growth()
    colonnade()
    rect_stability_scene("stability_rect_edge_on.gltf", [(unit_box, (0, 0.5, 0))], ((0, 1.0, 1.5), (1.2, 0.8), 90))
    rect_stability_scene("stability_rect_behind.gltf", [(unit_box, (0, 0.8, 0))], ((0.3, 2.5, 0.8), (1.4, 0.9), 60))
    rect_stability_scene("stability_rect_crossing.gltf", [(box((0.4, 1.5, 0.4)), (0.9, 1.5, 0))], ((0, 2.4, 0), (1.2, 1.2), 0))


if __name__ == "__main__":
    main()
