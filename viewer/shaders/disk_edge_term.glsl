// E for a uniform disk light, exactly as lutgen/disk_edge_term.h's disk_edge_term<float>
// (docs/coverage.md section 1): the edge line at distance d0 >= 0 from O, endpoints at
// signed positions a and b from the foot F, clamped to the chord [-h, h];
//   E = [atan(b, d0) - atan(a, d0) - d0 (b - a)] / (2 pi),  0 for d0 >= 1.
#include "pi.glsl"
float disk_edge_term(float d0, float a, float b) {
  if (!(d0 < 1.0)) return 0.0;
  float h = sqrt(max(0.0, 1.0 - d0 * d0));
  float lo = clamp(min(a, b), -h, h), hi = clamp(max(a, b), -h, h);
  float bracket = atan(hi, d0) - atan(lo, d0) - d0 * (hi - lo);
  return max(0.0, bracket / (2.0 * kPi));
}
