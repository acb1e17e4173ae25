// Culling for shadow rendering (thesis 5.1 and 5.4): the view frustum from the camera
// matrix, the light's sphere of influence against it, the casters in the light's range
// from the scene tree, and each shadow volume's box against the frustum.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "formats/shadow_asset.h"
#include "meshprep/scene_tree.h"

namespace wedge::viewer {

/// The inward planes of the frustum of `view_projection` (Gribb and Hartmann 2001). An
/// infinite far plane yields no far plane.
meshprep::Frustum frustum_planes(const glm::mat4& view_projection);

/// What culling kept and dropped for one light.
struct LightCulling {
  bool light_visible = true;           ///< 5.4 (a): sphere of influence meets the frustum
  std::vector<std::uint32_t> casters;  ///< meshes whose shadow volume must be drawn
  size_t out_of_range = 0;             ///< 5.4 (b): casters outside the sphere of influence
  size_t volumes_outside_view = 0;     ///< 5.4 (c): shadow-volume boxes outside the frustum
};

/// Culls the casters of `asset` for `light`. `extrusion` is how far volumes are extruded.
LightCulling cull_for_light(const ShadowAsset& asset, const meshprep::SceneTree& tree,
                            const AssetLight& light, double extrusion,
                            const meshprep::Frustum& frustum);

/// A pixel rectangle of a frame: x, y from the bottom left, then width and height.
struct ScreenRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The pixels that `box` can cover seen through `view_projection` in a `width` x `height`
/// frame: its corners' bounding rectangle, grown by a pixel and clipped to the frame; the
/// whole frame when the box reaches behind the eye (a projected bound would be wrong
/// there); nothing when the box is empty.
ScreenRect screen_rect(const Aabb& box, const glm::mat4& view_projection, int width, int height);

}  // namespace wedge::viewer
