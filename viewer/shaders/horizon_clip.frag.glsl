#version 450 core
// Each pixel's horizon fraction, min-blended into the intensity buffer (1 - C).
#include "interface.glsl"
#include "horizon.glsl"
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
layout(binding = TEXTURE_UNIT_NORMALS) uniform sampler2D normals;
uniform vec3 light_center;
uniform float light_radius;
uniform vec3 eye;
layout(location = 0) out float visible;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 p = texelFetch(positions, pixel, 0).xyz;
  vec3 n = texelFetch(normals, pixel, 0).xyz;
  if (isnan(p.x) || dot(n, n) == 0.0) discard;
  n = normalize(n);
  if (dot(n, eye - p) < 0.0) n = -n;  // the side the eye sees
  vec3 to_light = light_center - p;
  float D = length(to_light);
  if (D <= light_radius) discard;
  float v = horizon_fraction(dot(n, to_light) / D, light_radius / D);
  if (v >= 1.0) discard;
  visible = v;
}
