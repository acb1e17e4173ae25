#version 450 core
// A planar light's limits, min-blended into the intensity buffer (1 - C) over the whole
// screen (docs/scenes.md section 9): nothing on the unlit side of the light's plane, and
// for a uniform rectangle at most its share above the surface's own tangent plane (the
// contract's receiver-as-occluder rule; a bound the truth never exceeds, as for the
// sphere's horizon clip). The half-plane a tangent plane cuts from the light is
// alpha + beta x + gamma y > 0 in the light frame; its share of the square is the area of
// the square clipped to it, over 4.
#include "interface.glsl"
#include "light_plane.glsl"
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
layout(binding = TEXTURE_UNIT_NORMALS) uniform sampler2D normals;
uniform vec3 light_center;
uniform vec3 eye;
// False for a textured light, where only the unlit side is clipped: a constant of the
// program variant (planar_clip.cpp), since llvmpipe would run the uniform light's clip,
// masked, for a textured one too.
const bool uniform_light = PLANAR_CLIP_UNIFORM_LIGHT != 0;
layout(location = 0) out float visible;

// The area of the square [-1, 1]^2 where alpha + beta x + gamma y > 0, over 4
// (Sutherland-Hodgman on the four corners, the shoelace formula summed as each vertex of
// the clipped polygon comes, in the same order as over a list of them, but with no list:
// llvmpipe keeps a dynamically indexed local array in memory).
float twice_area = 0.0;
vec2 first_kept, last_kept;
bool kept_any = false;

void keep(vec2 v) {
  if (kept_any) twice_area += cross2(last_kept, v);
  else first_kept = v;
  kept_any = true;
  last_kept = v;
}

float square_share_above(float alpha, float beta, float gamma) {
  const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
  for (int i = 0; i < 4; ++i) {
    vec2 p = corners[i], q = corners[(i + 1) % 4];
    float sp = alpha + beta * p.x + gamma * p.y, sq = alpha + beta * q.x + gamma * q.y;
    if (sp > 0.0) keep(p);
    if ((sp > 0.0) != (sq > 0.0)) keep(mix(p, q, sp / (sp - sq)));
  }
  if (kept_any) twice_area += cross2(last_kept, first_kept);
  return clamp(0.5 * twice_area / 4.0, 0.0, 1.0);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 p = texelFetch(positions, pixel, 0).xyz;
  if (isnan(p.x)) discard;
  float v = 1.0;
  if (!(light_height(p, light_center) > 0.0)) {
    v = 0.0;
  } else if (uniform_light) {
    vec3 n = texelFetch(normals, pixel, 0).xyz;
    if (dot(n, n) > 0.0) {
      if (dot(n, eye - p) < 0.0) n = -n;  // the side the eye sees
      v = square_share_above(dot(light_center - p, n), light_half_size.x * dot(light_u, n),
                             light_half_size.y * dot(light_v, n));
    }
  }
  if (v >= 1.0) discard;
  visible = v;
}
