// The custom properties that DCC tools put into glTF `extras`, read the way exporters
// actually write them. Blender 3.4, for one, has no boolean custom property: a user who
// unticks "castShadows" exports `"castShadows": 0`, and a light's radius lands on the
// light's extras or on its node's, depending on where the property was added.
#pragma once

#include <tiny_gltf.h>

#include <optional>
#include <string>
#include <vector>

#include "formats/light_shape.h"

namespace wedge {

/// `extras.castShadows` of the object that `what` names ("node 3 'crate'", "mesh 0"):
/// true or false for the JSON booleans and for the numbers 0 and 1; nothing when the key
/// is absent. Any other value (a string, 2, an object) adds a warning to `warnings` that
/// names the object and says that it was assumed to cast, and gives nothing.
std::optional<bool> cast_shadows_extra(const tinygltf::Value& extras, const std::string& what,
                                       std::vector<std::string>& warnings);

/// `extras.radius` of the object that `what` names, in metres; nothing when absent.
/// Throws InputError naming `what` when it is present but not a positive finite number.
std::optional<double> radius_extra(const tinygltf::Value& extras, const std::string& what);

/// A node's `extras.wedgeLight` (docs/scenes.md section 9), as authored.
struct WedgeLightExtra {
  AssetLightShape shape = AssetLightShape::sphere;
  double width = 0, height = 0;  ///< rect: `size`, in the node's local units
  std::string texture;           ///< rect: the texture's path relative to the glTF; may be empty
  double radius = 0;             ///< sphere: its radius, metres
  double range = 0;              ///< optional; 0 means unlimited
};

/// `extras.wedgeLight` of the node that `what` names; nothing when absent. Throws
/// InputError naming `what` and the key when it is present but malformed: a shape other
/// than rect or sphere, a size that is not two positive numbers, a radius that is not
/// positive, a texture that is not a string, a negative range.
std::optional<WedgeLightExtra> wedge_light_extra(const tinygltf::Value& extras,
                                                 const std::string& what);

}  // namespace wedge
