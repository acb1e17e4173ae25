#include "lutgen/planar_light_sampler.h"

#include <algorithm>

namespace wedge {

namespace {

// The cell k with cdf[k] <= u < cdf[k + 1] among cells of non-zero width, and the
// fraction of the way through it.
std::pair<int, double> invert(const double* cdf, int cells, double u) {
  const double* at = std::upper_bound(cdf + 1, cdf + cells, u) - 1;
  int k = static_cast<int>(at - cdf);
  while (k > 0 && cdf[k + 1] == cdf[k]) --k;  // only u = 1 can land on an empty cell
  const double width = cdf[k + 1] - cdf[k];
  return {k, width > 0 ? std::clamp((u - cdf[k]) / width, 0.0, 1.0) : 0.5};
}

}  // namespace

PlanarLightSampler::PlanarLightSampler(const PlanarLight& light) {
  if (!light.texture) return;
  const LightTexture& t = *light.texture;
  width_ = t.width;
  height_ = t.height;
  row_cdf_.assign(height_ + 1, 0.0);
  column_cdf_.assign(static_cast<size_t>(height_) * (width_ + 1), 0.0);
  for (int r = 0; r < height_; ++r) {
    double* columns = &column_cdf_[static_cast<size_t>(r) * (width_ + 1)];
    for (int c = 0; c < width_; ++c) columns[c + 1] = columns[c] + t.at(c, r);
    const double row_sum = columns[width_];
    for (int c = 1; c <= width_; ++c) columns[c] = row_sum > 0 ? columns[c] / row_sum : 0.0;
    columns[width_] = 1.0;
    row_cdf_[r + 1] = row_cdf_[r] + row_sum;
  }
  const double total = row_cdf_[height_];  // > 0: load_light_texture refuses a dark one
  for (double& value : row_cdf_) value /= total;
  row_cdf_[height_] = 1.0;
}

glm::dvec2 PlanarLightSampler::sample(glm::dvec2 unit) const {
  if (width_ == 0) return 2.0 * unit - 1.0;
  const auto [row, down] = invert(row_cdf_.data(), height_, unit.y);
  const auto [column, across] =
      invert(&column_cdf_[static_cast<size_t>(row) * (width_ + 1)], width_, unit.x);
  // Row 0 is the top (y = 1); the fraction runs down through the row.
  return {-1.0 + 2.0 * (column + across) / width_, 1.0 - 2.0 * (row + down) / height_};
}

}  // namespace wedge
