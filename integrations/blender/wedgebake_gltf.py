# wedgebake's Blender add-on: the stock glTF 2.0 exporter, with the shadow settings an
# artist already made in Blender written where meshprep reads them.
#
# Blender's glTF exporter writes a point light without its Radius, drops every area light,
# and ignores an object's Visibility > Shadow. This add-on hooks the exporter's
# user-extension interface (a module-level glTF2ExportUserExtension class, whose
# gather_node_hook runs on every node it writes) and adds, on export:
#
# - a point light's Radius (shadow_soft_size) as the node's extras.radius, unless the
#   object carries its own custom property "radius" (that one wins, as in meshprep);
# - an area light as the node's extras.wedgeLight, a rectangle (docs/scenes.md section 9):
#   SQUARE and RECTANGLE exactly, DISK and ELLIPSE as the rectangle of the same area and
#   axes (sides scaled by sqrt(pi)/2), with a note in the console. The light's custom
#   distance, when on, becomes its range. An object custom property "wedgeLight" (a
#   dictionary) adds what Blender has no setting for, such as a "texture";
# - Visibility > Shadow unticked on an object as extras.castShadows false.
#
# Install: Edit > Preferences > Add-ons > Install, pick this file, tick "wedgebake glTF
# shadows". Then File > Export > glTF 2.0 with Punctual Lights ticked.
import math

bl_info = {
    "name": "wedgebake glTF shadows",
    "description": "Writes light radii, area lights and shadow visibility into glTF exports "
                   "for wedgebake's meshprep",
    "blender": (3, 4, 0),
    "version": (0, 1, 0),
    "location": "File > Export > glTF 2.0",
    "category": "Import-Export",
}

# A disk of diameter d has the area of a square of side d * sqrt(pi) / 2.
EQUAL_AREA_SIDE = math.sqrt(math.pi) / 2


def _extras(gltf2_node):
    extras = gltf2_node.extras
    return dict(extras) if isinstance(extras, dict) else {}


def _object_property(blender_object, name):
    return blender_object.get(name) if hasattr(blender_object, "get") else None


def _area_light(blender_object):
    """The extras.wedgeLight of an area light object, and a note when its shape is not a
    rectangle, or (None, reason) when it cannot be one."""
    light = blender_object.data
    note = None
    if light.shape == "SQUARE":
        size = [light.size, light.size]
    elif light.shape == "RECTANGLE":
        size = [light.size, light.size_y]
    elif light.shape == "DISK":
        size = [light.size * EQUAL_AREA_SIDE] * 2
        note = "disk written as the square of the same area"
    elif light.shape == "ELLIPSE":
        size = [light.size * EQUAL_AREA_SIDE, light.size_y * EQUAL_AREA_SIDE]
        note = "ellipse written as the rectangle of the same area and axes"
    else:
        return None, "area shape " + light.shape + " is not known"
    wedge_light = {"shape": "rect", "size": [float(s) for s in size]}
    if getattr(light, "use_custom_distance", False):
        wedge_light["range"] = float(light.cutoff_distance)
    authored = _object_property(blender_object, "wedgeLight")
    if authored is not None and hasattr(authored, "to_dict"):
        authored = authored.to_dict()
    if isinstance(authored, dict):
        # What Blender has no setting for (a texture) comes from the custom property;
        # the shape and size are the light's own.
        for key, value in authored.items():
            wedge_light.setdefault(key, value)
    return wedge_light, note


class glTF2ExportUserExtension:
    """Called by Blender's glTF exporter for every node it writes."""

    def gather_node_hook(self, gltf2_node, blender_object, export_settings):
        if blender_object is None:
            return
        extras = _extras(gltf2_node)
        said = None
        if blender_object.type == "LIGHT":
            light = blender_object.data
            if light.type == "POINT" and "radius" not in extras:
                extras["radius"] = float(light.shadow_soft_size)
                said = "radius %g m (Blender's Radius)" % light.shadow_soft_size
            elif light.type == "AREA":
                wedge_light, note = _area_light(blender_object)
                if wedge_light is None:
                    said = "skipped: " + note
                else:
                    extras["wedgeLight"] = wedge_light
                    said = "rectangle %g x %g m" % tuple(wedge_light["size"])
                    if note:
                        said += " (" + note + ")"
        elif not getattr(blender_object, "visible_shadow", True):
            extras["castShadows"] = False
            said = "casts no shadow (Visibility > Shadow is off)"
        if said is not None:
            gltf2_node.extras = extras
            print("wedgebake: %s: %s" % (blender_object.name, said))


def register():
    """Nothing to register: the exporter finds glTF2ExportUserExtension on enabled add-ons."""


def unregister():
    """Nothing to unregister."""
