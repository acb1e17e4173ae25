#include "lutgen/detail/triangulate.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "core/geometry.h"
#include "lutgen/convex_polygon.h"

namespace wedge {

namespace {

bool inside_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

}  // namespace

std::vector<Triangle> triangulate_polygon(const Loop3& polygon) {
  std::vector<Triangle> triangles;
  if (polygon.size() < 3) return triangles;
  const glm::dvec3 normal = newell_normal(polygon.size(), [&](size_t i) { return polygon[i]; });
  const double length = glm::length(normal);
  if (!(length > 0)) return triangles;
  const glm::dvec3 n = normal / length;
  const auto [u, v] = orthonormal_basis(n);
  // In the (u, v) basis the polygon is counter-clockwise, because n is its Newell normal.
  std::vector<glm::dvec2> flat;
  for (const glm::dvec3& p : polygon) flat.emplace_back(glm::dot(p, u), glm::dot(p, v));
  std::vector<size_t> remaining(polygon.size());
  for (size_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
  while (remaining.size() > 3) {
    const size_t count = remaining.size();
    bool clipped = false;
    for (size_t k = 0; k < count && !clipped; ++k) {
      const size_t i0 = remaining[(k + count - 1) % count];
      const size_t i1 = remaining[k];
      const size_t i2 = remaining[(k + 1) % count];
      if (cross(flat[i1] - flat[i0], flat[i2] - flat[i1]) <= 0) continue;  // reflex
      bool ear = true;
      for (size_t j : remaining) {
        if (j == i0 || j == i1 || j == i2) continue;
        if (inside_triangle(flat[j], flat[i0], flat[i1], flat[i2])) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      triangles.push_back({polygon[i0], polygon[i1], polygon[i2]});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) {
      // Only collinear runs are left (no convex vertex): the rest has no area.
      return triangles;
    }
  }
  triangles.push_back({polygon[remaining[0]], polygon[remaining[1]], polygon[remaining[2]]});
  return triangles;
}

}  // namespace wedge
