#include "lutgen/ground_truth.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>

namespace wedge {

double intersect_triangle(glm::dvec3 origin, glm::dvec3 direction, const Triangle& triangle) {
  const glm::dvec3 edge1 = triangle.b - triangle.a;
  const glm::dvec3 edge2 = triangle.c - triangle.a;
  const glm::dvec3 pvec = glm::cross(direction, edge2);
  const double det = glm::dot(edge1, pvec);
  if (det == 0) return -1;
  const double inv = 1.0 / det;
  const glm::dvec3 tvec = origin - triangle.a;
  const double u = glm::dot(tvec, pvec) * inv;
  if (u < 0 || u > 1) return -1;
  const glm::dvec3 qvec = glm::cross(tvec, edge1);
  const double v = glm::dot(direction, qvec) * inv;
  if (v < 0 || u + v > 1) return -1;
  return glm::dot(edge2, qvec) * inv;
}

namespace {

VisibilityEstimate binomial(int visible, int samples) {
  VisibilityEstimate estimate;
  estimate.samples = samples;
  estimate.visible = static_cast<double>(visible) / samples;
  estimate.standard_error = std::sqrt(estimate.visible * (1.0 - estimate.visible) / samples);
  return estimate;
}

bool blocked_before(glm::dvec3 origin, glm::dvec3 direction, double distance,
                    const std::vector<Triangle>& occluders) {
  for (const Triangle& triangle : occluders) {
    const double t = intersect_triangle(origin, direction, triangle);
    if (t > 0 && t < distance) return true;
  }
  return false;
}

}  // namespace

VisibilityEstimate planar_ground_truth(glm::dvec3 p, const PlanarLight& light,
                                       const PlanarLightSampler& sampler,
                                       const std::vector<Triangle>& occluders, int strata,
                                       std::uint64_t seed) {
  if (!light.lights(p)) return binomial(0, strata * strata);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  int visible = 0;
  for (int i = 0; i < strata; ++i) {
    for (int j = 0; j < strata; ++j) {
      const glm::dvec2 unit((i + jitter(random)) / strata, (j + jitter(random)) / strata);
      const glm::dvec3 offset = light.point_at(sampler.sample(unit)) - p;
      const double distance = glm::length(offset);
      visible += blocked_before(p, offset / distance, distance, occluders) ? 0 : 1;
    }
  }
  return binomial(visible, strata * strata);
}

VisibilityEstimate ground_truth_visibility(glm::dvec3 p, const SphereLight& light,
                                           const std::vector<Triangle>& occluders, int strata,
                                           std::uint64_t seed) {
  const auto frame = common_plane_frame(p, light);
  if (!frame) return {};
  const double d = frame->distance;
  const double r = light.radius;
  const double cos_max = std::sqrt((d - r) * (d + r)) / d;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  int visible = 0;
  for (int i = 0; i < strata; ++i) {
    for (int j = 0; j < strata; ++j) {
      const double u1 = (i + jitter(random)) / strata;
      const double u2 = (j + jitter(random)) / strata;
      const double cos_theta = 1.0 - u1 * (1.0 - cos_max);
      const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
      const double phi = 2.0 * std::numbers::pi * u2;
      const glm::dvec3 direction = frame->u * (sin_theta * std::cos(phi)) +
                                   frame->v * (sin_theta * std::sin(phi)) + frame->w * cos_theta;
      // Distance to where the ray enters the light sphere.
      const double along = d * cos_theta;
      const double entry = along - std::sqrt(std::max(0.0, r * r - d * d + along * along));
      visible += blocked_before(p, direction, entry, occluders) ? 0 : 1;
    }
  }
  return binomial(visible, strata * strata);
}

}  // namespace wedge
