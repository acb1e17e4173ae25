// Coverage of the light by one projected silhouette loop (docs/coverage.md section 1):
//   C(P) = [O inside P] - sum_e sigma_e E(a_e, a_{e+1}).
// Every sign, and the inside test, is decided for one symbolically perturbed centre
// O' = (eps, eps^2), eps -> 0+ (Simulation of Simplicity, Edelsbrunner & Muecke 1990), so
// the classification is consistent and C stays continuous across exact ties such as a
// silhouette vertex projecting exactly onto the light's centre (docs/accuracy.md).
#pragma once

#include <functional>

#include "lutgen/convex_polygon.h"
#include "lutgen/light_shape.h"

namespace wedge {

/// Sign of orient(a, b, O') for O' = (eps, eps^2): +1 when O' lies left of a->b, -1 when
/// right, 0 only when a == b. Expands cross(b-a, O'-a) = cross(a,b) - eps (b.y-a.y) +
/// eps^2 (b.x-a.x) and takes the first non-zero coefficient.
int perturbed_side(glm::dvec2 a, glm::dvec2 b);

/// E(a, b) for the perturbed centre O': equal to shape.edge_term away from ties, and its
/// one-sided limit at them (O on the edge's line, or an endpoint at O). At an endpoint on
/// O the limit is a sector fraction, not the table's limiting value 0.
double perturbed_edge_term(const LightShape& shape, glm::dvec2 a, glm::dvec2 b);

/// The classification a loop's coverage is built from.
struct LoopClassification {
  int orientation = 0;  ///< +1 counter-clockwise, -1 clockwise, 0 zero area
  int winding = 0;      ///< winding number of the loop around O'
  bool inside = false;  ///< [O inside P]: winding == orientation != 0
};

/// Classifies a projected loop about O' (winding by upward/downward crossings of the ray
/// from O' along +x, decided with perturbed_side, so it agrees with every sigma_e).
LoopClassification classify_loop(const Polygon2& loop);

/// Returns E for edge `index`, running from `a` to `b` in the light frame.
using EdgeTermFunction = std::function<double(size_t index, glm::dvec2 a, glm::dvec2 b)>;

/// C(P) for a closed loop in either orientation, convex or not, with per-edge terms from
/// `edge_term` and sigma_e, [O inside P] from classify_loop. Zero-area loops give 0.
/// The result is not clamped.
double loop_coverage(const Polygon2& loop, const EdgeTermFunction& edge_term);

/// C(P) with the exact perturbed per-edge terms of `shape`.
double exact_loop_coverage(const Polygon2& loop, const LightShape& shape);

}  // namespace wedge
