// Ray-traced ground truth, with its standard error: for a sphere light the unoccluded
// fraction of directions sampled uniformly in solid angle over the cone it subtends from
// the fragment (docs/coverage.md section 6); for a planar light the unoccluded share of
// its area, weighted by its texture (docs/scenes.md section 9).
#pragma once

#include <cstdint>
#include <vector>

#include "lutgen/detail/triangulate.h"
#include "lutgen/planar_light_sampler.h"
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

/// Estimates V(p) of docs/scenes.md section 9 for a planar light: strata x strata jittered
/// samples of [0, 1)^2 mapped by `sampler` onto the light (stratified over its area and
/// weighted by its texture, so every sample weighs the same); a sample is visible when
/// no occluder is hit between p and it. V = 0 on the unlit side. `seed` makes the jitter
/// deterministic per point.
VisibilityEstimate planar_ground_truth(glm::dvec3 p, const PlanarLight& light,
                                       const PlanarLightSampler& sampler,
                                       const std::vector<Triangle>& occluders, int strata,
                                       std::uint64_t seed);

/// Ray-triangle intersection (Moeller & Trumbore 1997): the distance along the unit
/// direction, or a negative value on a miss.
double intersect_triangle(glm::dvec3 origin, glm::dvec3 direction, const Triangle& triangle);

}  // namespace wedge
