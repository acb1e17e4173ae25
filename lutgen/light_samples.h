// The light sample set of the depth-complexity methods (`common-fused` and the
// viewer's `wedge-fused`): K points of equal weight over the light, in its frame with O at
// the origin (the unit disk of a sphere light, the square of a planar one). Both sides use this one
// rule, so the CPU column and the GPU method see the same samples
// (viewer/shaders/light_samples.glsl restates it).
#pragma once

#include <glm/vec2.hpp>
#include <vector>

#include "lutgen/planar_light.h"

namespace wedge {

/// The golden angle pi (3 - sqrt 5), in radians: the turn between consecutive samples.
inline constexpr double kGoldenAngle = 2.39996322972865332;

/// `count` samples of the unit disk: Vogel's sunflower spiral (H. Vogel, "A better way to
/// construct the sunflower head", Math. Biosci. 44, 1979). Sample k lies at radius
/// sqrt((k + 1/2) / K) and angle k times the golden angle plus `rotation`. Each stands for
/// an equal share of the disk's area, and together they cover it with no cluster and no
/// gap (stratified in radius by construction, in angle by the golden ratio's slow rational
/// approximation), which a jittered grid mapped to the disk does not.
std::vector<glm::dvec2> disk_samples(int count, double rotation = 0.0);

/// `count` samples of equal weight over a planar light's square frame [-1, 1]^2, in
/// proportion to its measure: the golden-ratio lattice ((k + 1/2) / K, frac(k / phi)) of
/// the unit square, stratified in both axes, through the light's inverse cumulative
/// distribution (PlanarLightSampler, which keeps strata for a textured light).
std::vector<glm::dvec2> planar_light_samples(const PlanarLight& light, int count);

}  // namespace wedge
