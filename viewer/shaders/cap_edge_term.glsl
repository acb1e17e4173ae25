// E in solid angle, exactly as lutgen/cap_edge_term.h's cap_edge_term<float> (derived
// there): the light as the spherical cap it subtends, tan(theta_max) = tan_cone, with the
// same line and clamping as the disk. Every part is written without cancellation, so it
// stays accurate in float for tiny cones: psi - asin(k sin psi) through one atan.
#include "pi.glsl"
float cap_deficit(float psi, float k, float one_minus_k2) {
  float sin_psi = sin(psi), cos_psi = cos(psi);
  float cos_alpha = sqrt(max(0.0, 1.0 - k * k * sin_psi * sin_psi));
  return atan(sin_psi * one_minus_k2 / (cos_alpha + k * cos_psi),
              cos_psi * cos_alpha + k * sin_psi * sin_psi);
}
float cap_edge_term(float d0, float a, float b, float tan_cone) {
  if (!(d0 < 1.0)) return 0.0;
  float h = sqrt(max(0.0, 1.0 - d0 * d0));
  float psi_a = atan(clamp(min(a, b), -h, h), d0);
  float psi_b = atan(clamp(max(a, b), -h, h), d0);
  float s2 = d0 * d0 * tan_cone * tan_cone;
  float k = 1.0 / sqrt(1.0 + s2);
  float one_minus_k2 = s2 * k * k;
  float t2 = tan_cone * tan_cone;
  float cos_max = 1.0 / sqrt(1.0 + t2);
  float one_minus_cos = t2 * cos_max * cos_max / (1.0 + cos_max);
  float deficit = cap_deficit(psi_b, k, one_minus_k2) - cap_deficit(psi_a, k, one_minus_k2);
  return clamp(((psi_b - psi_a) - deficit / one_minus_cos) / (2.0 * kPi), 0.0, 0.5);
}
