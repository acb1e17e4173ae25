#version 450 core
// wedge-thesis's halves: thesis 4.2.2 and 6.3 in unit-sphere space, as lutgen's
// project_thesis_edge: the geoPlane through the edge and p, the basePoint (the light's
// centre projected onto it), the lightPlane through the basePoint facing p, the endpoints
// projected orthogonally onto it; then the disk's E for the segment at height |d0| with
// endpoints -d1 or d1 (same side) and d2. Early fragment tests: the stencil is zeroed for
// every fragment of the half, also those the shader discards.
layout(early_fragment_tests) in;
#include "interface.glsl"
#include "disk_edge_term.glsl"
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
uniform vec3 light_center;
uniform float light_radius;
uniform vec3 edge_a, edge_b;
uniform float sign_of_half;  // +1 outer (adds), -1 inner (subtracts)
layout(location = 0) out float coverage;
void main() {
  vec4 surface = texelFetch(positions, ivec2(gl_FragCoord.xy), 0);
  if (isnan(surface.x)) discard;
  float scale = 1.0 / light_radius;
  vec3 p = surface.xyz * scale, c = light_center * scale, a = edge_a * scale, b = edge_b * scale;
  vec3 normal = cross(a - p, b - p);
  if (length(normal) == 0.0) discard;
  normal = normalize(normal);
  float d0 = dot(c - a, normal);
  vec3 base = c - d0 * normal;
  vec3 towards = p - base;
  if (length(towards) == 0.0) discard;
  vec3 light_normal = normalize(towards);
  vec3 to_a = a - dot(a - base, light_normal) * light_normal - base;
  vec3 to_b = b - dot(b - base, light_normal) * light_normal - base;
  float d1 = length(to_a), d2 = length(to_b);
  bool same = dot(to_a, to_b) > 0.0;
  float E = disk_edge_term(abs(d0), same ? d1 : -d1, d2);
  if (E <= 0.0) discard;
  coverage = sign_of_half * E;
}
