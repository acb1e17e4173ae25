#version 450 core
// Each pixel's horizon fraction, min-blended into the intensity buffer (1 - C).
#include "interface.glsl"
#include "horizon.glsl"
#include "seen_surface.glsl"
uniform vec3 light_center;
uniform float light_radius;
layout(location = 0) out float visible;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 p = seen_point(pixel);
  if (isnan(p.x)) discard;
  vec3 n = seen_normal(pixel, p);
  if (dot(n, n) == 0.0) discard;
  vec3 to_light = light_center - p;
  float D = length(to_light);
  if (D <= light_radius) discard;
  float v = horizon_fraction(dot(n, to_light) / D, light_radius / D);
  if (v >= 1.0) discard;
  visible = v;
}
