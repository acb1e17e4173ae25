// Occluder fusion under the common-plane projection (`common-union`): the
// light's coverage by the union of projected occluder polygons, exactly. The union is
// computed with exact predicates and constructions (CGAL's Boolean set operations on
// Epeck), and its coverage is the sum over its boundary of the per-edge terms
// (docs/coverage.md section 1), outer boundaries counting positive and holes negative: by
// Green's theorem that is the measure of light covered by the union, with no overlap
// counted twice (the wedge methods' additive rule counts it twice and clamps).
#pragma once

#include <vector>

#include "lutgen/convex_polygon.h"
#include "lutgen/loop_coverage.h"

namespace wedge {

/// The boundary loops of the union of `polygons` (simple polygons in either orientation;
/// degenerate ones add nothing), outer boundaries counter-clockwise and holes clockwise,
/// with coordinates rounded to double from the exact result.
std::vector<Polygon2> union_boundaries(const std::vector<Polygon2>& polygons);

/// The coverage of the light by the union of `polygons`: the sum over union_boundaries of
/// each loop's signed coverage (loop_coverage, positive for a counter-clockwise loop),
/// with E from `edge_term`. Not clamped; it lies in [0, 1] up to rounding.
double union_coverage(const std::vector<Polygon2>& polygons, const EdgeTermFunction& edge_term);

}  // namespace wedge
