// The per-edge term measured in solid angle: the light as the spherical cap it subtends
// from the fragment, instead of the flat disk of the common plane. This removes the
// common-plane method's only approximation (docs/coverage.md section 6 measures truth in
// solid angle).
//
// Derivation (this project's). Central (gnomonic) projection from the fragment maps great
// circles to lines, so the edge's plane through the fragment is still the line at
// distance d0 (unit-disk units) in the common plane, and the disk's rim is the cap's rim
// at polar angle theta_max, tan(theta_max) = t. Around the axis, at azimuth psi from the
// foot F, the line lies at polar angle theta_e with tan(theta_e) = s / cos(psi), s = d0 t.
// The solid angle beyond the line inside the cap is the integral of
// cos(theta_e) - cos(theta_max) over psi, and
//   integral cos(psi) / sqrt(cos^2 psi + s^2) dpsi = asin(sin(psi) / sqrt(1 + s^2)),
// so with psi = atan2(x, d0) for endpoint position x clamped to [-h, h] (the same
// clamping as the disk, since tan(theta_e) <= t iff cos(psi) >= d0):
//   E = [asin(sin psi_b / sqrt(1+s^2)) - asin(sin psi_a / sqrt(1+s^2))
//        - cos(theta_max) (psi_b - psi_a)] / (2 pi (1 - cos(theta_max))).
// As t -> 0 this tends to the disk's closed form.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wedge {

/// E in solid angle for the edge line at distance d0 >= 0 with endpoint positions a, b
/// (unit-disk units, as for disk_edge_term) and the cap's tan(theta_max) = tan_cone > 0.
/// Templated so the float instantiation is a shader's arithmetic.
namespace detail {

/// psi - asin(k sin(psi)) for k = 1/sqrt(1+s^2), without cancellation: with
/// alpha = asin(k sin psi), sin(psi - alpha) = sin(psi) (1 - k^2) / (cos(alpha) + k cos(psi))
/// and cos(psi - alpha) = cos(psi) cos(alpha) + k sin^2(psi), where 1 - k^2 = s^2 k^2.
template <typename Real>
Real cap_deficit(Real psi, Real k, Real one_minus_k2) {
  const Real sin_psi = std::sin(psi);
  const Real cos_psi = std::cos(psi);
  const Real cos_alpha = std::sqrt(std::max(Real(0), Real(1) - k * k * sin_psi * sin_psi));
  return std::atan2(sin_psi * one_minus_k2 / (cos_alpha + k * cos_psi),
                    cos_psi * cos_alpha + k * sin_psi * sin_psi);
}

}  // namespace detail

/// E in solid angle for the edge line at distance d0 >= 0 with endpoint positions a, b
/// (unit-disk units, as for disk_edge_term) and the cap's tan(theta_max) = tan_cone > 0.
/// Written as [(psi_b - psi_a) - (deficit_b - deficit_a) / (1 - cos theta_max)] / (2 pi),
/// every part computed without cancellation, so it stays accurate for tiny cones and in
/// float. Templated so the float instantiation is a shader's arithmetic.
template <typename Real>
Real cap_edge_term(Real d0, Real a, Real b, Real tan_cone) {
  if (!(d0 < Real(1))) return Real(0);
  const Real h = std::sqrt(std::max(Real(0), Real(1) - d0 * d0));
  const Real psi_a = std::atan2(std::clamp(std::min(a, b), -h, h), d0);
  const Real psi_b = std::atan2(std::clamp(std::max(a, b), -h, h), d0);
  const Real s2 = d0 * d0 * tan_cone * tan_cone;
  const Real k = Real(1) / std::sqrt(Real(1) + s2);
  const Real one_minus_k2 = s2 * k * k;
  const Real t2 = tan_cone * tan_cone;
  const Real cos_max = Real(1) / std::sqrt(Real(1) + t2);
  const Real one_minus_cos = t2 * cos_max * cos_max / (Real(1) + cos_max);  // sin^2 / (1 + cos)
  const Real deficit =
      detail::cap_deficit(psi_b, k, one_minus_k2) - detail::cap_deficit(psi_a, k, one_minus_k2);
  const Real e = ((psi_b - psi_a) - deficit / one_minus_cos) / (Real(2) * std::numbers::pi_v<Real>);
  return std::clamp(e, Real(0), Real(0.5));
}

}  // namespace wedge
