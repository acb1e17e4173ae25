// Triangulation of planar occluder polygons for the ray-traced ground truth, which treats
// each scene loop as an opaque surface (docs/scenes.md section 7).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "lutgen/projection.h"

namespace wedge {

/// A triangle in 3D (metres).
struct Triangle {
  glm::dvec3 a, b, c;
};

/// Ear-clipping triangulation of a simple planar polygon, convex or not, in either
/// orientation. The polygon is projected onto the plane of its Newell normal. Returns
/// n - 2 triangles; a degenerate polygon (fewer than 3 vertices or zero area) gives none.
std::vector<Triangle> triangulate_polygon(const Loop3& polygon);

}  // namespace wedge
