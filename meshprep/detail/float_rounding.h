// Rounding to the float an asset stores, so that everything derived from a position sees
// exactly the stored geometry.
#pragma once

namespace wedge::meshprep {

/// `x` rounded to the nearest float. The volatile is load-bearing: Debian's GCC 12.2 at
/// -O2 and -O3 folds the round trip double -> float -> double over std::array elements
/// into nothing (seen with -O2 on `p = {f[0], f[1], f[2]}` and with -O3 on a
/// per-component loop), which left the stored floats and the geometry derived from them
/// out of step.
inline double float_rounded(double x) {
  volatile float rounded = static_cast<float>(x);
  return rounded;
}

}  // namespace wedge::meshprep
