// The geometry helpers that baking and runtime share, each written once: a point as a
// glm vector, an orthonormal basis around a unit vector, and a polygon's Newell normal.
#pragma once

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace wedge {

/// `p` as a glm vector.
inline glm::dvec3 to_dvec3(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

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

}  // namespace wedge
