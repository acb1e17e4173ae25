#include "lutgen/loop_coverage.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace wedge {

namespace {

int sign_of(double value) { return (value > 0) - (value < 0); }

// E when one endpoint is exactly O and the other is `far`. Seen from O' the endpoint on O
// lies in direction (-1, -eps): just past angle pi. The sector that holds the edge runs
// from there to `far`'s direction the short way round; the triangle (O', O, far) cut off
// by the edge's line shrinks to nothing, so E is the sector's whole measure.
double endpoint_on_centre_term(const LightShape& shape, glm::dvec2 far) {
  const glm::dvec2 toward_centre(-1.0, 0.0);
  if (far.y > 0) return shape.sector_fraction(far, toward_centre);
  if (far.y < 0) return shape.sector_fraction(toward_centre, far);
  // On the x axis: on the +x side O' lies between the endpoints, just above the edge, so
  // E is the half-plane below; on the -x side the sector closes to nothing.
  return far.x > 0 ? shape.half_plane_fraction({0.0, -1.0}) : 0.0;
}

}  // namespace

int perturbed_side(glm::dvec2 a, glm::dvec2 b) {
  if (const int s = sign_of(cross(a, b))) return s;
  if (const int s = sign_of(-(b.y - a.y))) return s;
  return sign_of(b.x - a.x);
}

double perturbed_edge_term(const LightShape& shape, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 origin(0.0, 0.0);
  if (a == b) return 0.0;
  if (a == origin) return endpoint_on_centre_term(shape, b);
  if (b == origin) return endpoint_on_centre_term(shape, a);
  if (cross(a, b) != 0.0) return shape.edge_term(a, b);
  if (glm::dot(a, b) > 0) return 0.0;  // O on the line, outside the segment
  // O on the segment: H is the open half-plane away from O'.
  const glm::dvec2 right = right_normal(a, b);
  return shape.half_plane_fraction(perturbed_side(a, b) > 0 ? right : -right);
}

LoopClassification classify_loop(const Polygon2& loop) {
  LoopClassification result;
  result.orientation = sign_of(signed_area(loop));
  for (size_t i = 0, n = loop.size(); i < n; ++i) {
    const glm::dvec2 a = loop[i];
    const glm::dvec2 b = loop[(i + 1) % n];
    // O'.y = eps^2 > 0, so "y <= O'.y" is "y <= 0" and "y > O'.y" is "y > 0".
    if (a.y <= 0 && b.y > 0 && perturbed_side(a, b) > 0) ++result.winding;
    if (b.y <= 0 && a.y > 0 && perturbed_side(a, b) < 0) --result.winding;
  }
  result.inside = result.orientation != 0 && result.winding == result.orientation;
  return result;
}

double loop_coverage(const Polygon2& loop, const EdgeTermFunction& edge_term) {
  const LoopClassification classification = classify_loop(loop);
  if (classification.orientation == 0) return 0.0;
  // C = s (w - sum_e side_e E_e): for a counter-clockwise loop the inner side is the
  // left (side +1), for a clockwise loop the right; s folds both into one expression.
  double sum = 0;
  for (size_t i = 0, n = loop.size(); i < n; ++i) {
    const glm::dvec2 a = loop[i];
    const glm::dvec2 b = loop[(i + 1) % n];
    const int side = perturbed_side(a, b);
    if (side != 0) sum += side * edge_term(i, a, b);
  }
  return classification.orientation * (classification.winding - sum);
}

double exact_loop_coverage(const Polygon2& loop, const LightShape& shape) {
  return loop_coverage(
      loop, [&](size_t, glm::dvec2 a, glm::dvec2 b) { return perturbed_edge_term(shape, a, b); });
}

}  // namespace wedge
