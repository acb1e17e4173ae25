// The shape of a static light in a scene and in the shadow asset (docs/scenes.md
// section 9): a sphere (a KHR_lights_punctual point light with a radius), or a planar
// rectangle. lutgen's LightShape is another thing: the emission profile a coverage table
// integrates (disk, rect or textured).
#pragma once

#include <optional>
#include <string_view>

namespace wedge {

/// A static light's shape, as a scene's extras.wedgeLight and the asset's light entries
/// spell it: "sphere" or "rect".
enum class AssetLightShape { sphere, rect };

/// The shape's name as the formats spell it: "sphere" or "rect".
constexpr const char* light_shape_name(AssetLightShape shape) {
  return shape == AssetLightShape::rect ? "rect" : "sphere";
}

/// The shape that `name` spells, or nothing for any other word.
constexpr std::optional<AssetLightShape> parse_light_shape(std::string_view name) {
  if (name == "sphere") return AssetLightShape::sphere;
  if (name == "rect") return AssetLightShape::rect;
  return std::nullopt;
}

}  // namespace wedge
