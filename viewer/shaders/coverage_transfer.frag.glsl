#version 450 core
// Thesis 6.4's coverageTransfer, written for wedge-loop's float LoopBuffer. The per-loop
// rule needs the loop's projection from p to be a convex polygon (thesis 4.4 assumes it);
// the asset's convex flag says so only for the view from the light's centre. Where it
// fails at p (a large, close light; surfaces beside or on the caster), an edge that would
// mark "outside" may draw nothing, so the transfer checks it per pixel and falls back
// there to the volume count with the same signed sum (the wedge-batched rule).
#include "interface.glsl"
#include "wedge_buffer.glsl"
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
layout(binding = TEXTURE_UNIT_LOOP_BUFFER) uniform sampler2D loop_buffer;
uniform int first_wedge, wedge_count;
uniform vec3 light_center;
// False for a rectangle: a textured one's E is 0 wherever the region beyond an edge is
// dark, so an edge that sees the centre outside may draw nothing there, and a caster
// through the light's plane projects parts that cannot occlude; the volume count, which
// depends on neither, decides instead.
uniform bool per_loop_inside;
layout(location = 0) out float coverage;
vec3 loop_vertex(int i, vec3 p) { return wedges[first_wedge + i % wedge_count].a.xyz - p; }
// Whether the loop, projected from p, is a convex polygon: every vertex in front of p, and
// every turn the same way (the sign of det(v_i, v_i+1, v_i+2), which central projection
// keeps for points in front, as meshprep's loop_is_convex does from the light).
bool convex_from(vec3 p) {
  vec3 to_light = light_center - p;
  float near = 1e-6 * length(to_light);
  vec3 w = normalize(to_light);
  float turn = 0.0;
  for (int i = 0; i < wedge_count; ++i) {
    vec3 v0 = loop_vertex(i, p), v1 = loop_vertex(i + 1, p), v2 = loop_vertex(i + 2, p);
    if (dot(v0, w) <= near) return false;
    float t = dot(cross(v0, v1), v2);
    if (t * turn < 0.0) return false;
    if (t != 0.0) turn = t;
  }
  return true;
}
void main() {
  vec4 loop = texelFetch(loop_buffer, ivec2(gl_FragCoord.xy), 0);
  float hard = loop.r;
  if (per_loop_inside && loop.a > 0.0 &&
      convex_from(texelFetch(positions, ivec2(gl_FragCoord.xy), 0).xyz))
    hard = loop.g == 0.0 ? 1.0 : 0.0;
  float c = hard + loop.b;
  if (c == 0.0) discard;
  coverage = c;
}
