// The viewer's camera: a look-at view and a perspective projection with an infinite far
// plane, which z-fail stencil shadows need so that extruded caps are never clipped
// (thesis 3.3; Everitt and Kilgard 2002). Depth is reversed (1 at the near plane, 0 at
// infinity) for a zero-to-one clip range (glClipControl) and a float depth buffer, so
// depth keeps float's relative precision at every distance: with 24-bit depth from 20 m
// away, a caster standing on the ground z-fought it along the contact line, and those
// pixels were most of the wedge methods' error.
#pragma once

#include <glm/glm.hpp>

#include "formats/aabb.h"
#include "formats/shadow_asset.h"

namespace wedge::viewer {

/// A perspective camera in world space (metres).
struct Camera {
  glm::dvec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y_degrees = 50;
  double near_plane = 0.05;

  /// Projection times view for an image of `aspect` = width / height.
  glm::mat4 view_projection(double aspect) const;
  /// The reversed infinite projection alone: clip z = near_plane, clip w = -z_view.
  glm::dmat4 projection(double aspect) const;
};

/// The eye point of a camera's `view_projection`: it maps the eye to (0, 0, c, 0), so the
/// eye is the inverse image of +z.
glm::vec3 eye_of(const glm::mat4& view_projection);

/// A camera looking at the centre of `bounds` from above and to the side, far enough to
/// see all of it.
Camera default_camera(const Aabb& bounds);

/// The box of what a frame draws: every caster's render mesh and every receiver. Unlike
/// the scene tree's bounds it leaves the lights out, so a model lit from far above still
/// fills the default view.
Aabb drawn_bounds(const ShadowAsset& asset);

}  // namespace wedge::viewer
