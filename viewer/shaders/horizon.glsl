// The fraction of a sphere light above a surface's horizon, as viewer/methods/
// horizon_clip.h's horizon_fraction() in double: the cone of directions to the light
// (half-angle asin(sin_max)) against the plane whose normal makes elevation
// asin(sin_elevation) with the cone's axis (Tovchigrechko and Vakser, "How common is the
// funnel-like energy landscape in protein-protein interactions?", 2001, eq. 2, with one
// cap a hemisphere). For small lights the disk's segment, where the cap formula's terms
// cancel in float.
#include "pi.glsl"
float horizon_fraction(float sin_elevation, float sin_max) {
  if (sin_elevation >= sin_max) return 1.0;
  if (sin_elevation <= -sin_max) return 0.0;
  float cos_max = sqrt(1.0 - sin_max * sin_max);
  if (sin_max < 0.05) {
    float t = sin_elevation / sin_max;
    return 1.0 - (acos(t) - t * sqrt(1.0 - t * t)) / kPi;
  }
  float cos_phi = -sin_elevation, sin_phi = sqrt(1.0 - cos_phi * cos_phi);
  float below = 2.0 * (kPi - acos(clamp(cos_phi / sin_max, -1.0, 1.0)) -
                       cos_max * acos(clamp(-cos_phi * cos_max / (sin_phi * sin_max), -1.0, 1.0)));
  float cap = 2.0 * kPi * sin_max * sin_max / (1.0 + cos_max);
  return clamp(1.0 - below / cap, 0.0, 1.0);
}
