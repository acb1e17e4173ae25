// What the window shows of the lights themselves (docs/scenes.md section 9): a planar
// light's outline drawn over the shaded frame, and the key-driven turning of light 0.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "formats/shadow_asset.h"

namespace wedge::viewer {

/// Draws each rectangle light's outline (its four edges, and a tick from its centre along
/// the emission, 1/4 of its shorter side) into `rgb` (8-bit RGB, top row first, `width` x
/// `height`) as seen through `view_projection`, in yellow. Parts behind the eye are left
/// out; sphere lights draw nothing.
void draw_light_outlines(std::vector<std::uint8_t>& rgb, int width, int height,
                         const glm::mat4& view_projection, const ShadowAsset& asset);

/// Turns a rectangle light about the world's up axis (y) by `yaw` radians, then about its
/// own u axis by `tilt` radians, keeping u and v unit and orthogonal. Spheres are left as
/// they are.
void turn_light(AssetLight& light, double yaw, double tilt);

}  // namespace wedge::viewer
