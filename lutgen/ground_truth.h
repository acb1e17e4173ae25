// Ray-traced ground truth: the unoccluded fraction of directions sampled uniformly in
// solid angle over the cone that a sphere light subtends from the fragment
// (docs/coverage.md section 6), with its standard error.
#pragma once

#include <cstdint>
#include <vector>

#include "lutgen/detail/triangulate.h"
#include "lutgen/projection.h"

namespace wedge {

/// A visible fraction estimate.
struct VisibilityEstimate {
  double visible = 1;         ///< in [0, 1]
  double standard_error = 0;  ///< sqrt(v (1 - v) / N), the binomial bound
  int samples = 0;
};

/// Estimates the visible fraction of `light` from `p` against opaque `occluders` with
/// strata x strata jittered stratified samples of the cone (cos(theta) uniform in
/// [cos(theta_max), 1] with cos(theta_max) = sqrt(1 - R^2/D^2), phi uniform). A ray is
/// blocked by a triangle hit before it enters the light sphere. `seed` makes the jitter
/// deterministic per point. A fragment inside the light sees it fully (visible = 1).
VisibilityEstimate ground_truth_visibility(glm::dvec3 p, const SphereLight& light,
                                           const std::vector<Triangle>& occluders, int strata,
                                           std::uint64_t seed);

/// Ray-triangle intersection (Moeller & Trumbore 1997): the distance along the unit
/// direction, or a negative value on a miss.
double intersect_triangle(glm::dvec3 origin, glm::dvec3 direction, const Triangle& triangle);

}  // namespace wedge
