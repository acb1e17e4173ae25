// Convex polygons in the light's 2D frame and their exact clipping by half-planes. The
// exact per-edge term of non-disk lights is the measure of (light ∩ sector ∩ half-plane),
// an intersection of convex sets (docs/coverage.md section 1).
#pragma once

#include <glm/vec2.hpp>
#include <vector>

namespace wedge {

/// A polygon as its vertex list, counter-clockwise for convex regions built here.
using Polygon2 = std::vector<glm::dvec2>;

/// The closed half-plane { x : dot(normal, x) >= offset }.
struct HalfPlane {
  glm::dvec2 normal;
  double offset = 0;
};

/// 2D cross product (z of the 3D cross product): > 0 when b is counter-clockwise of a.
inline double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

/// Clips a convex polygon by a half-plane (Sutherland-Hodgman, one plane). Vertices on
/// the boundary are kept; the result is convex and may be empty.
Polygon2 clip(const Polygon2& polygon, const HalfPlane& plane);

/// Signed area by the shoelace formula: > 0 for counter-clockwise polygons.
double signed_area(const Polygon2& polygon);

/// The square [-1,1]^2, counter-clockwise: the rectangular light of docs/coverage.md section 1.
Polygon2 unit_square();

/// The normal pointing to the right of the direction a -> b (not normalized).
inline glm::dvec2 right_normal(glm::dvec2 a, glm::dvec2 b) { return {b.y - a.y, a.x - b.x}; }

/// The half-plane of points x with cross(a, x) >= 0 (left of the ray from O along a).
HalfPlane left_of_ray(glm::dvec2 a);

}  // namespace wedge
