#include "lutgen/planar_light.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace wedge {

glm::dvec3 PlanarLight::emission() const { return -glm::cross(u, v); }

bool PlanarLight::lights(glm::dvec3 p) const { return glm::dot(p - center, emission()) > 0; }

glm::dvec3 PlanarLight::point_at(glm::dvec2 xy) const {
  return center + xy.x * half_size.x * u + xy.y * half_size.y * v;
}

double PlanarLight::bounding_radius() const { return glm::length(half_size); }

std::unique_ptr<LightShape> PlanarLight::shape() const {
  return make_light_shape(shape_name(), texture.get());
}

Polygon2 project_to_light_plane(const PlanarLight& light, glm::dvec3 p, const Loop3& loop) {
  const glm::dvec3 towards_light = -light.emission();
  const double height = glm::dot(p - light.center, light.emission());  // p's distance, > 0
  // A tiny fraction of the distance in front of p keeps the central projection finite;
  // such a vertex projects far outside the light, where E no longer changes.
  const double near = 1e-9 * height;
  Loop3 clipped =
      clip_loop(loop, [&](glm::dvec3 q) { return glm::dot(q - p, towards_light) - near; });
  clipped =
      clip_loop(clipped, [&](glm::dvec3 q) { return height - glm::dot(q - p, towards_light); });
  Polygon2 projected;
  if (clipped.size() < 3) return projected;
  for (const glm::dvec3& q : clipped) {
    const glm::dvec3 hit = p + (q - p) * (height / glm::dot(q - p, towards_light));
    projected.emplace_back(glm::dot(hit - light.center, light.u) / light.half_size.x,
                           glm::dot(hit - light.center, light.v) / light.half_size.y);
  }
  return projected;
}

bool clip_edge_to_square(glm::dvec2& a, glm::dvec2& b) {
  const glm::dvec2 d = b - a;
  double enter = -1e300, leave = 1e300;  // the line a + t d inside the square
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (std::abs(a[axis]) > 1) return false;
      continue;
    }
    const double t0 = (-1 - a[axis]) / d[axis], t1 = (1 - a[axis]) / d[axis];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  if (enter > leave) return false;
  const glm::dvec2 start = a;
  a = start + std::clamp(0.0, enter, leave) * d;
  b = start + std::clamp(1.0, enter, leave) * d;
  return true;
}

}  // namespace wedge
