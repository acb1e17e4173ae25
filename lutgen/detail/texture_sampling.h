// Texture filtering exactly as a GPU does it (OpenGL 4.5 core, section 8.14): texel
// centres at (i + 0.5)/N, clamp-to-edge, linear weights from the fractional position.
// GPUs compute the weights in fixed point: D3D11 requires, and current GPUs and Mesa's
// llvmpipe use, 8 fractional bits of texel position, so weights come in steps of 1/256.
#pragma once

#include <algorithm>
#include <cmath>

namespace wedge {

/// The two texels and the weight of the second for linear filtering along one axis of N
/// texels at normalized coordinate t, with clamp-to-edge wrapping.
struct LinearTap {
  int first = 0;
  int second = 0;
  double weight = 0;  ///< of `second`; `first` gets 1 - weight
};

/// Fractional bits of texel position a GPU keeps when filtering.
inline constexpr int kGpuSubtexelBits = 8;

/// Computes the linear tap for coordinate t on an axis of n texels. With subtexel_bits
/// > 0 the texel position is rounded to that many fractional bits first, as a GPU does;
/// 0 keeps full precision.
inline LinearTap linear_tap(double t, int n, int subtexel_bits = kGpuSubtexelBits) {
  double x = std::clamp(t * n - 0.5, -1.0, static_cast<double>(n));
  if (subtexel_bits > 0) {
    const double steps = std::ldexp(1.0, subtexel_bits);
    x = std::round(x * steps) / steps;
  }
  const double floor_x = std::floor(x);
  const int i = static_cast<int>(floor_x);
  return {std::clamp(i, 0, n - 1), std::clamp(i + 1, 0, n - 1), x - floor_x};
}

/// The texel that nearest filtering picks at coordinate t on an axis of n texels.
inline int nearest_texel(double t, int n) {
  return static_cast<int>(std::clamp(std::floor(t * n), 0.0, static_cast<double>(n - 1)));
}

}  // namespace wedge
