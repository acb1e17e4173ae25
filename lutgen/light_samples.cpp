#include "lutgen/light_samples.h"

#include <cmath>

#include "lutgen/planar_light_sampler.h"

namespace wedge {

std::vector<glm::dvec2> disk_samples(int count, double rotation) {
  std::vector<glm::dvec2> samples;
  samples.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double radius = std::sqrt((k + 0.5) / count);
    const double angle = k * kGoldenAngle + rotation;
    samples.push_back(radius * glm::dvec2(std::cos(angle), std::sin(angle)));
  }
  return samples;
}

std::vector<glm::dvec2> planar_light_samples(const PlanarLight& light, int count) {
  const PlanarLightSampler sampler(light);
  constexpr double kInverseGoldenRatio = 0.61803398874989484820;
  std::vector<glm::dvec2> samples;
  samples.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double along = k * kInverseGoldenRatio;
    samples.push_back(sampler.sample({(k + 0.5) / count, along - std::floor(along)}));
  }
  return samples;
}

}  // namespace wedge
