#include "lutgen/convex_polygon.h"

#include <glm/geometric.hpp>

namespace wedge {

Polygon2 clip(const Polygon2& polygon, const HalfPlane& plane) {
  Polygon2 result;
  const size_t n = polygon.size();
  result.reserve(n + 1);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 p = polygon[i];
    const glm::dvec2 q = polygon[(i + 1) % n];
    const double sp = glm::dot(plane.normal, p) - plane.offset;
    const double sq = glm::dot(plane.normal, q) - plane.offset;
    if (sp >= 0) result.push_back(p);
    if ((sp >= 0) != (sq >= 0)) result.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return result;
}

double signed_area(const Polygon2& polygon) {
  double twice = 0;
  for (size_t i = 0, n = polygon.size(); i < n; ++i)
    twice += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

Polygon2 unit_square() { return {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}; }

HalfPlane left_of_ray(glm::dvec2 a) { return {{-a.y, a.x}, 0.0}; }

}  // namespace wedge
