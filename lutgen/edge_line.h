// A projected edge described by its line (docs/coverage.md section 1): the distance d0 of
// the line from O and the signed positions of the endpoints from the foot F.
#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "lutgen/convex_polygon.h"

namespace wedge {

/// The line through A and B, seen from O at the origin.
struct EdgeLine {
  double d0 = 0;               ///< distance from O to the line, >= 0
  double a = 0, b = 0;         ///< positions of A and B along the line, from F
  glm::dvec2 foot{0, 0};       ///< F, the foot of the perpendicular from O
  glm::dvec2 direction{1, 0};  ///< unit direction from A towards B
};

/// Describes the line through a and b; a != b is required. edge_line(b, a) is the same
/// line with the positions negated, bit for bit, so the two faces of a mesh that share an
/// edge get equal E and their terms cancel. d0 = |a x b| / |b - a| keeps its accuracy
/// when one endpoint lies near O and the other far away (a clipped vertex projects to
/// ~1e9): its rounding error is about epsilon * min(|a|, |b|).
inline EdgeLine edge_line(glm::dvec2 a, glm::dvec2 b) {
  EdgeLine line;
  const double length = glm::length(b - a);
  line.direction = (b - a) / length;
  line.d0 = std::abs(cross(a, b)) / length;
  line.a = glm::dot(a, line.direction);
  line.b = glm::dot(b, line.direction);
  line.foot = a - line.a * line.direction;
  return line;
}

}  // namespace wedge
