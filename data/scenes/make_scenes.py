#!/usr/bin/env python3
"""Writes the bundled comparison scenes (docs/scenes.md section 7).

The square scenes are the docs/accuracy.md setup: a square occluder of side 2 parallel
to the receiver plane z = 0, under a sphere light of radius R at height 4, occluder at
height h. The grid spans the whole shadow: the outer penumbra reaches
1 + (1 + R) h / (4 - h) from the centre.

The tie scenes put occluder vertices and edges exactly in line with the light's centre
for receivers on the grid (the grid holds x = 0 and y = 0), the failure points of
docs/accuracy.md's stability section.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, scene):
    with open(os.path.join(HERE, name), "w") as out:
        json.dump(scene, out, indent=1)
        out.write("\n")


for h in (1, 2, 3):
    for r in (0.5, 1.5):
        if 4 - h <= r:
            continue  # the occluder would cut into the light sphere
        extent = round(1 + (1 + r) * h / (4 - h) + 0.5, 3)
        write(f"square_h{h}_r{r}.json", {
            "light": {"center": [0, 0, 4], "radius": r},
            "loops": [[[-1, -1, h], [1, -1, h], [1, 1, h], [-1, 1, h]]],
            "receivers": {"grid": {"z": 0, "min": [-extent, -extent],
                                   "max": [extent, extent], "n": 121}},
        })

# Corner of a square exactly above the light's centre's foot: edges along x = 0 and y = 0.
write("tie_corner.json", {
    "light": {"center": [0, 0, 4], "radius": 0.5},
    "loops": [[[0, 0, 2], [2, 0, 2], [2, 2, 2], [0, 2, 2]]],
    "receivers": {"grid": {"z": 0, "min": [-1.5, -1.5], "max": [1.5, 1.5], "n": 61}},
})

# A non-convex (L-shaped) occluder whose reflex vertex lies on the light's axis.
write("tie_reflex.json", {
    "light": {"center": [0, 0, 4], "radius": 0.5},
    "loops": [[[-1.5, -1.5, 2], [1.5, -1.5, 2], [1.5, 0, 2], [0, 0, 2], [0, 1.5, 2],
               [-1.5, 1.5, 2]]],
    "receivers": {"grid": {"z": 0, "min": [-1.5, -1.5], "max": [1.5, 1.5], "n": 61}},
})

# Two overlapping squares: the additive rule over-darkens where penumbrae overlap.
write("two_squares.json", {
    "light": {"center": [0, 0, 4], "radius": 1.0},
    "loops": [[[-1.5, -1, 2], [0.3, -1, 2], [0.3, 1, 2], [-1.5, 1, 2]],
              [[-0.3, -1, 2.5], [1.5, -1, 2.5], [1.5, 1, 2.5], [-0.3, 1, 2.5]]],
    "receivers": {"grid": {"z": 0, "min": [-4, -4], "max": [4, 4], "n": 61}},
})

# Closed meshes as occluders: a cube (convex) and an L-shaped prism (non-convex).
write("cube_mesh.json", {
    "light": {"center": [0, 0, 5], "radius": 0.6},
    "loops": [],
    "meshes": [{"file": "../meshes/cube.obj", "scale": 0.8, "translate": [0, 0, 2]}],
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 61}},
})
write("l_prism_mesh.json", {
    "light": {"center": [0.3, 0.2, 5], "radius": 0.6},
    "loops": [],
    "meshes": [{"file": "../meshes/l_prism.off", "scale": 1.2, "translate": [0, 0, 2]}],
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 61}},
})
CRATES = [{"file": "../meshes/cube.obj", "scale": 0.5, "translate": [-0.6, -0.4, 1.0]},
          {"file": "../meshes/cube.obj", "scale": 0.4, "translate": [0.5, 0.2, 1.6]},
          {"file": "../meshes/cube.obj", "scale": 0.35, "translate": [-0.1, 0.6, 2.4]},
          {"file": "../meshes/cube.obj", "scale": 0.3, "translate": [0.3, -0.7, 2.0]}]
# Stacked crates under a large light (occluder fusion): four closed cubes at different heights
# whose penumbrae overlap, and rays that enter two or three of them: the additive rule
# counts every overlap twice, so only fusing methods get this scene right.
write("crates_mesh.json", {
    "light": {"center": [0.2, 0.1, 5], "radius": 1.2},
    "loops": [],
    "meshes": CRATES,
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 61}},
})

# The same crates under the textured softbox, 1.8 x 1.2 m (occluder fusion under a planar light).
write("softbox_crates_mesh.json", {
    "light": {"shape": "rect", "center": [0.2, 0.1, 4.5], "u": [1, 0, 0], "v": [0, 1, 0],
              "halfSize": [0.9, 0.6], "texture": "../textures/softbox.png"},
    "loops": [],
    "meshes": CRATES,
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 61}},
})

# Two boxes under a uniform rectangle, one through the light's plane: beyond
# the plane a caster occludes nothing, and where the plane cuts it the silhouettes that
# clipping leaves open must be closed.
write("rect_crossing_mesh.json", {
    "light": {"shape": "rect", "center": [0, 0, 2.4], "u": [1, 0, 0], "v": [0, 1, 0],
              "halfSize": [0.6, 0.6]},
    "loops": [],
    "meshes": [{"file": "../meshes/cube.obj", "scale": 0.3, "translate": [0.3, 0.0, 2.3]},
               {"file": "../meshes/cube.obj", "scale": 0.3, "translate": [-0.3, 0.2, 1.5]}],
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 41}},
})

# Planar lights (docs/scenes.md section 9): the square occluder under a 1.2 x 0.8 m
# rectangle at height 4 emitting down (-(u x v) = -z), uniform and textured by the
# bundled softbox; and the rectangle tilted 30 degrees about x, so the projection's
# axes are not the receiver's.
RECT = {"shape": "rect", "center": [0, 0, 4], "u": [1, 0, 0], "v": [0, 1, 0],
        "halfSize": [0.6, 0.4]}
SQUARE = [[[-1, -1, 2], [1, -1, 2], [1, 1, 2], [-1, 1, 2]]]
GRID = {"grid": {"z": 0, "min": [-2.6, -2.6], "max": [2.6, 2.6], "n": 81}}
write("rect_square.json", {"light": RECT, "loops": SQUARE, "receivers": GRID})
write("softbox_square.json", {"light": dict(RECT, texture="../textures/softbox.png"),
                              "loops": SQUARE, "receivers": GRID})
TILT = 30 * 3.141592653589793 / 180
write("softbox_tilted_cube.json", {
    "light": {"shape": "rect", "center": [0.4, -0.3, 4.5], "u": [1, 0, 0],
              "v": [0, round(math.cos(TILT), 12),
                    round(math.sin(TILT), 12)],
              "halfSize": [0.7, 0.5], "texture": "../textures/softbox.png"},
    "loops": [],
    "meshes": [{"file": "../meshes/cube.obj", "scale": 0.8, "translate": [0, 0, 2]}],
    "receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 61}},
})
