# Builds a scene in Blender with nothing but Blender's own settings (no custom properties
# except a texture) and exports it with the stock glTF exporter and the wedgebake add-on
# (integrations/blender/wedgebake_gltf.py, found through BLENDER_USER_SCRIPTS). Run:
# BLENDER_USER_SCRIPTS=DIR blender -b --factory-startup --python blender_addon_scene.py -- OUT.glb
#
# What tests/meshprep_blender_test.cpp asserts about the export:
# - Lamp: a point light with Radius 0.3 (radius 0.3 from the add-on, no warning);
# - Softbox: a 1.2 x 0.8 m RECTANGLE area light at Blender (0, -1, 3), pointing straight
#   down, with a custom property wedgeLight = {"texture": "softbox.png"};
# - Disk: a DISK area light of size 1 at Blender (3, 0, 4), tilted, with a custom
#   distance of 12 m (its range);
# - Crate casts; Ground (Visibility > Shadow off) does not.
import sys

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
# After the factory settings, which reset the preferences' add-on list.
bpy.ops.preferences.addon_enable(module="wedgebake_gltf")
if "wedgebake_gltf" not in bpy.context.preferences.addons:
    raise RuntimeError("the wedgebake_gltf add-on is not in BLENDER_USER_SCRIPTS/addons")

bpy.ops.mesh.primitive_cube_add(size=1, location=(0, 0, 0.5))
bpy.context.active_object.name = "Crate"
bpy.ops.mesh.primitive_plane_add(size=10, location=(0, 0, 0))
ground = bpy.context.active_object
ground.name = "Ground"
ground.visible_shadow = False

bpy.ops.object.light_add(type='POINT', location=(1, 2, 6))
lamp = bpy.context.active_object
lamp.name = "Lamp"
lamp.data.shadow_soft_size = 0.3

# An area light emits along its local -Z: unrotated, it shines straight down.
bpy.ops.object.light_add(type='AREA', location=(0, -1, 3))
softbox = bpy.context.active_object
softbox.name = "Softbox"
softbox.data.shape = 'RECTANGLE'
softbox.data.size = 1.2
softbox.data.size_y = 0.8
softbox["wedgeLight"] = {"texture": "softbox.png"}

bpy.ops.object.light_add(type='AREA', location=(3, 0, 4), rotation=(0.4, 0, 0))
disk = bpy.context.active_object
disk.name = "Disk"
disk.data.shape = 'DISK'
disk.data.size = 1.0
disk.data.use_custom_distance = True
disk.data.cutoff_distance = 12.0

bpy.ops.export_scene.gltf(filepath=sys.argv[-1], export_format='GLB', export_extras=True,
                          export_lights=True, export_yup=True, export_apply=True)
