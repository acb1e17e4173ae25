// The viewer's camera: a look-at view and a perspective projection with an infinite far
// plane, which z-fail stencil shadows need so that extruded caps are never clipped
// (thesis 3.3; Everitt and Kilgard 2002).
#pragma once

#include <glm/glm.hpp>

#include "formats/aabb.h"

namespace wedge::viewer {

/// A perspective camera in world space (metres).
struct Camera {
  glm::dvec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y_degrees = 50;
  double near_plane = 0.05;

  /// Projection times view for an image of `aspect` = width / height.
  glm::mat4 view_projection(double aspect) const;
};

/// A camera looking at the centre of `bounds` from above and to the side, far enough to
/// see all of it.
Camera default_camera(const Aabb& bounds);

}  // namespace wedge::viewer
