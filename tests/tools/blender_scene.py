# Builds a small scene in Blender and exports it with Blender's stock glTF exporter, the
# way an artist would hand it to meshprep. Run: blender -b --factory-startup --python
# blender_scene.py -- OUT.glb
#
# What the end-to-end test asserts about the export (tests/meshprep_blender_test.cpp):
# - Crate and Pillar cast (no property);
# - Ground does not: an object custom property castShadows = False, which Blender 3.4
#   stores as an integer, so the node's extras say "castShadows": 0;
# - Backdrop does not: the property is on its mesh data (the glTF mesh's extras);
# - Card casts but is a single open plane: meshprep must warn that it looks like a
#   receiver;
# - Lamp's radius 0.25 is on the light data (the light's extras), Bulb's 0.4 on the
#   object (the node's extras), and Plain has none (the --light-radius fallback, warned).
# - Softbox is a planar light authored as docs/blender.md says: Blender's glTF exporter writes
#   no area lights, so an Empty carries a custom property "wedgeLight" (a dictionary,
#   exported as the node's extras.wedgeLight) with shape, size, texture and range. The
#   rectangle lies in the Empty's local XZ plane and emits along its local +Y (the
#   exporter turns Blender's local X, Z, +Y into glTF's local X, Y, -Z), so an Empty
#   rotated -90 degrees about X emits straight down.
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)

bpy.ops.mesh.primitive_cube_add(size=1, location=(0, 0, 0.5))
bpy.context.active_object.name = "Crate"
bpy.ops.mesh.primitive_cylinder_add(vertices=16, radius=0.3, depth=2, location=(2, 1, 1))
bpy.context.active_object.name = "Pillar"

bpy.ops.mesh.primitive_plane_add(size=10, location=(0, 0, 0))
ground = bpy.context.active_object
ground.name = "Ground"
ground["castShadows"] = False

bpy.ops.mesh.primitive_plane_add(size=4, location=(0, 4, 2), rotation=(1.5708, 0, 0))
backdrop = bpy.context.active_object
backdrop.name = "Backdrop"
backdrop.data["castShadows"] = 0

bpy.ops.mesh.primitive_plane_add(size=1, location=(-2, -1, 1.5), rotation=(0.3, 0.2, 0))
bpy.context.active_object.name = "Card"

bpy.ops.object.light_add(type='POINT', location=(1, 2, 6))
lamp = bpy.context.active_object
lamp.name = "Lamp"
lamp.data["radius"] = 0.25
bpy.ops.object.light_add(type='POINT', location=(-3, 1, 5))
bulb = bpy.context.active_object
bulb.name = "Bulb"
bulb["radius"] = 0.4
bpy.ops.object.light_add(type='POINT', location=(3, -2, 4))
bpy.context.active_object.name = "Plain"

bpy.ops.object.empty_add(type='PLAIN_AXES', location=(0, -1, 3), rotation=(-1.5707963267948966, 0, 0))
softbox = bpy.context.active_object
softbox.name = "Softbox"
softbox["wedgeLight"] = {"shape": "rect", "size": [1.2, 0.8], "texture": "softbox.png", "range": 10.0}

# The settings docs/blender.md gives: custom properties (extras)
# and punctual lights on, +Y up (glTF's convention, Blender's default).
bpy.ops.export_scene.gltf(filepath=sys.argv[-1], export_format='GLB', export_extras=True,
                          export_lights=True, export_yup=True, export_apply=True)
