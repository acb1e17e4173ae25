#include "viewer/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace wedge::viewer {

glm::mat4 Camera::view_projection(double aspect) const {
  const glm::dmat4 view = glm::lookAt(eye, target, up);
  const glm::dmat4 projection =
      glm::infinitePerspective(glm::radians(fov_y_degrees), aspect, near_plane);
  return glm::mat4(projection * view);
}

Camera default_camera(const Aabb& bounds) {
  const glm::dvec3 lo(bounds.min[0], bounds.min[1], bounds.min[2]);
  const glm::dvec3 hi(bounds.max[0], bounds.max[1], bounds.max[2]);
  Camera camera;
  camera.target = 0.5 * (lo + hi);
  const double radius = 0.5 * glm::length(hi - lo);
  camera.eye = camera.target + glm::normalize(glm::dvec3(0.6, 0.8, 1.0)) *
                                   (radius / std::sin(glm::radians(camera.fov_y_degrees / 2)));
  camera.near_plane = std::max(1e-3, radius * 1e-3);
  return camera;
}

}  // namespace wedge::viewer
