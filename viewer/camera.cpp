#include "viewer/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace wedge::viewer {

glm::dmat4 Camera::projection(double aspect) const {
  // Reversed-Z infinite perspective for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE):
  // depth = z_clip / w_clip = near / distance along the view axis.
  const double focal = 1 / std::tan(glm::radians(fov_y_degrees) / 2);
  glm::dmat4 p(0.0);
  p[0][0] = focal / aspect;
  p[1][1] = focal;
  p[2][3] = -1;
  p[3][2] = near_plane;
  return p;
}

glm::mat4 Camera::view_projection(double aspect) const {
  return glm::mat4(projection(aspect) * glm::lookAt(eye, target, up));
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

Aabb drawn_bounds(const ShadowAsset& asset) {
  Aabb bounds;
  for (const AssetMesh& mesh : asset.meshes) bounds.add(render_bounds(mesh));
  for (const AssetReceiver& receiver : asset.receivers)
    for (const auto& p : receiver.positions) bounds.add(std::array<double, 3>{p[0], p[1], p[2]});
  return bounds.empty() ? asset.tree.bounds : bounds;
}

glm::vec3 eye_of(const glm::mat4& view_projection) {
  const glm::dvec4 eye = glm::inverse(glm::dmat4(view_projection)) * glm::dvec4(0, 0, 1, 0);
  return glm::vec3(eye / eye.w);
}

}  // namespace wedge::viewer
