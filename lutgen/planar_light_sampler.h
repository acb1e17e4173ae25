// Sampling a planar light in proportion to its measure (docs/scenes.md section 9): uniform
// over the rectangle, or weighted by the texture through its inverse cumulative
// distribution (rows by their sums, then columns within the row; the texture is
// piecewise constant, so the map is exact and a stratified input stays stratified).
// The ground truth of `lutgen compare` and the viewer's Embree reference share it.
#pragma once

#include <glm/vec2.hpp>
#include <vector>

#include "lutgen/planar_light.h"

namespace wedge {

/// Maps [0, 1)^2 onto the light frame [-1, 1]^2 with density T / integral of T.
class PlanarLightSampler {
 public:
  explicit PlanarLightSampler(const PlanarLight& light);
  /// The light-frame point for the uniform pair `unit`.
  glm::dvec2 sample(glm::dvec2 unit) const;

 private:
  int width_ = 0, height_ = 0;      // 0 for a uniform rectangle
  std::vector<double> row_cdf_;     // height + 1 values, 0 to 1
  std::vector<double> column_cdf_;  // per row, width + 1 values, 0 to 1
};

}  // namespace wedge
