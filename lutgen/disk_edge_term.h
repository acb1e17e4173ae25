// The closed form of the per-edge term for a uniform disk light (docs/coverage.md section 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wedge {

/// E for a disk light from the edge line's distance d0 >= 0 to O and the signed positions
/// a, b of its endpoints along the line, measured from the foot F of the perpendicular:
///   E = [atan2(b, d0) - atan2(a, d0) - d0 (b - a)] / (2 pi),  a, b clamped to [-h, h],
///   h = sqrt(1 - d0^2), and E = 0 for d0 >= 1.
/// The bracket is the sector's area minus triangle (O, a, b). Order of a and b does not
/// matter. Templated so the float instantiation is the shader's analytic (ALU) form.
template <typename Real>
Real disk_edge_term(Real d0, Real a, Real b) {
  if (!(d0 < Real(1))) return Real(0);
  const Real h = std::sqrt(std::max(Real(0), Real(1) - d0 * d0));
  const Real lo = std::clamp(std::min(a, b), -h, h);
  const Real hi = std::clamp(std::max(a, b), -h, h);
  const Real bracket = std::atan2(hi, d0) - std::atan2(lo, d0) - d0 * (hi - lo);
  return std::max(Real(0), bracket / (Real(2) * std::numbers::pi_v<Real>));
}

/// g(d0, d) = E of an edge running from F to distance d along the line (same formula
/// with a = 0, b = d >= 0). The sphere3d tables are built from it: "diff" is
/// g(d1) + g(d2) and "same" is |g(d2) - g(d1)| (thesis section 4.2.2).
inline double disk_half_term(double d0, double d) { return disk_edge_term(d0, 0.0, d); }

}  // namespace wedge
