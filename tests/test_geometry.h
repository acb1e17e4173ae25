// Independent reference geometry for the tests: regions measured by exact convex clipping
// of fine polygons, never through the code under test's own formulas.
#pragma once

#include <cmath>
#include <numbers>

#include "lutgen/convex_polygon.h"

namespace wedge::testing {

/// A regular n-gon inscribed in the unit circle, counter-clockwise, scaled so its area
/// equals pi (the disk's area), which makes its clipped areas approximate the disk's
/// to O(1/n^2).
inline Polygon2 disk_polygon(int n) {
  const double area_scale =
      std::sqrt(std::numbers::pi / (0.5 * n * std::sin(2 * std::numbers::pi / n)));
  Polygon2 polygon;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    polygon.emplace_back(area_scale * std::cos(t), area_scale * std::sin(t));
  }
  return polygon;
}

/// Clips `region` by every edge's inner half-plane of a convex counter-clockwise polygon.
inline Polygon2 clip_by_convex(Polygon2 region, const Polygon2& convex_ccw) {
  for (size_t i = 0, n = convex_ccw.size(); i < n && region.size() >= 3; ++i) {
    const glm::dvec2 a = convex_ccw[i];
    const glm::dvec2 b = convex_ccw[(i + 1) % n];
    const glm::dvec2 d = b - a;
    region = clip(region, {{-d.y, d.x}, -d.y * a.x + d.x * a.y});
  }
  return region;
}

/// |area| of a polygon, 0 for fewer than 3 vertices.
inline double area_of(const Polygon2& polygon) {
  return polygon.size() < 3 ? 0.0 : std::abs(signed_area(polygon));
}

}  // namespace wedge::testing
