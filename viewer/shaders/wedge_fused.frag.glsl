#version 450 core
// wedge-fused, pass 1 of 3 over the light's potential silhouettes (docs/scenes.md section
// 10): an edge that is a silhouette from the pixel's point p (lifted off its surface,
// fused_edges.glsl) adds -sigma_e E_e to the
// light's coverage, so the buffer ends as 1 - DC(O) + sum sigma_e E_e, the exact mean of
// 1 - DC over the light; and marks the pixel with its caster, or as complex where a
// second caster or a caster of more than one layer crosses the light there (only those
// pixels take samples, pass 2).
// Early fragment tests: the depth test runs before the shader, so pixels it fails leave
// no marks (image writes are side effects the late test would not undo).
layout(early_fragment_tests) in;
flat in int wedge_index;
#include "wedge_term.glsl"
#include "fused_edges.glsl"
layout(binding = IMAGE_UNIT_FUSED_MARKS, r32ui) uniform coherent uimage2D fused_marks;
layout(location = 0) out float coverage;
void main() {
  vec3 p;
  if (!point_in_wedge(p)) discard;
  vec3 lifted = lifted_receiver(p);
  int faces = front_faces(wedge_index, lifted);
  if (faces != 1 && faces != 2) discard;  // not a silhouette: DC does not change across it
  vec3 a = wedges[wedge_index].a.xyz, b = wedges[wedge_index].b.xyz;
  vec3 witness = front_witness(wedge_index, faces);
  p = edge_viewpoint(p, lifted, a, b, witness);
  if (light_shape == LIGHT_SHAPE_RECT && !clip_edge_before_light(p, light_height(p, light_center), a, b))
    discard;
  float E = light_edge_term(p, a, b);
  if (E <= 0.0) discard;  // crosses none of the light
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec4 caster = fused_edges[wedge_index].caster;
  uint mark = uint(caster.x + 1);
  if (caster.y == 0) {
    imageAtomicExchange(fused_marks, pixel, uint(FUSED_COMPLEX));
  } else {
    uint before = imageAtomicCompSwap(fused_marks, pixel, 0u, mark);
    if (before != 0u && before != mark) imageAtomicExchange(fused_marks, pixel, uint(FUSED_COMPLEX));
  }
  coverage = -inner_side(p, a, b, witness) * E;
}
