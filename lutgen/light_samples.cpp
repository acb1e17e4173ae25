#include "lutgen/light_samples.h"

#include <cmath>

namespace wedge {

glm::dvec2 disk_sample(int k, int count, double rotation) {
  const double radius = std::sqrt((k + 0.5) / count);
  const double angle = k * kGoldenAngle + rotation;
  return radius * glm::dvec2(std::cos(angle), std::sin(angle));
}

std::vector<glm::dvec2> disk_samples(int count, double rotation) {
  std::vector<glm::dvec2> samples;
  samples.reserve(count);
  for (int k = 0; k < count; ++k) samples.push_back(disk_sample(k, count, rotation));
  return samples;
}

}  // namespace wedge
