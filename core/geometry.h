// The geometry helpers that baking and runtime share, each written once: a point as a
// glm vector, an orthonormal basis around a unit vector, and a polygon's Newell normal.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace wedge {

/// `p` as a glm vector.
inline glm::dvec3 to_dvec3(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

/// -1, 0 or +1: the sign of `value` (0 for 0 and -0).
inline int sign_of(double value) { return (value > 0) - (value < 0); }

/// An orthonormal basis (u, v, n) of a unit vector n, right-handed (u x v = n).
struct OrthonormalBasis {
  glm::dvec3 u, v;
};

/// The basis around n from the coordinate axis least aligned with it: u = n x X
/// normalized, or n x Y where |n.x| >= 0.9, so the cross product never loses more than
/// about one digit; v = n x u. viewer/shaders/basis.glsl is the same rule in GLSL, so a
/// point projects to the same (u, v) coordinates on both sides.
inline OrthonormalBasis orthonormal_basis(const glm::dvec3& n) {
  const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(n, axis));
  return {u, glm::cross(n, u)};
}

/// Newell's normal of the closed polygon points[0..count): twice its vector area, exact
/// in direction for any planar polygon (also with collinear or repeated points) and
/// oriented by the polygon's rotational order (Newell 1972, as given by Sutherland,
/// Sproull and Schumacker, "A Characterization of Ten Hidden-Surface Algorithms", 1974).
/// `at(i)` returns point i as a glm::dvec3.
template <typename PointAt>
glm::dvec3 newell_normal(size_t count, const PointAt& at) {
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < count; ++i) {
    const glm::dvec3 p = at(i), q = at((i + 1) % count);
    normal +=
        glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
  }
  return normal;
}

/// The squared distance from `p` to the triangle (a, b, c), by the Voronoi regions of its
/// corners, edges and face (Ericson, "Real-Time Collision Detection", 2005, section
/// 5.1.5). A triangle whose sides meet at under 1e-6 radians is taken as its three
/// sides, where the region tests would misjudge which side is nearest.
inline double squared_distance_to_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                           const glm::dvec3& b, const glm::dvec3& c) {
  const auto squared = [&](const glm::dvec3& q) { return glm::dot(p - q, p - q); };
  const glm::dvec3 ab = b - a, ac = c - a;
  const glm::dvec3 normal = glm::cross(ab, ac);
  if (glm::dot(normal, normal) <= 1e-12 * glm::dot(ab, ab) * glm::dot(ac, ac)) {
    const auto to_side = [&](const glm::dvec3& s, const glm::dvec3& t) {
      const glm::dvec3 st = t - s;
      const double length2 = glm::dot(st, st);
      const double u = length2 > 0 ? std::clamp(glm::dot(p - s, st) / length2, 0.0, 1.0) : 0.0;
      return squared(s + st * u);
    };
    return std::min({to_side(a, b), to_side(b, c), to_side(c, a)});
  }
  const glm::dvec3 ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squared(a);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squared(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return squared(a + ab * (d1 / (d1 - d3)));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squared(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return squared(a + ac * (d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return squared(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double sum = va + vb + vc;
  return squared(a + ab * (vb / sum) + ac * (vc / sum));
}

}  // namespace wedge
