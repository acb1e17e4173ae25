#version 450 core
// wedge-fused's pass over the light's potential silhouettes (docs/scenes.md section 10):
// an edge that is a silhouette from the pixel's point p (lifted off its surface,
// fused_edges.glsl) and crosses the light adds -sigma_e E_e to the light's coverage, so
// the buffer ends as 1 - DC(O) + sum sigma_e E_e, the exact mean of 1 - DC over the light;
// joins the pixel's list; and marks the pixel with its caster, or as complex where a
// second caster or a caster of more than one layer crosses the light there, the first
// such fragment putting the pixel on the list of those the sample pass takes
// (fused_samples.comp.glsl).
// Early fragment tests: the depth test runs before the shader, so pixels it fails add no
// list nodes (storage writes are side effects the late test would not undo).
layout(early_fragment_tests) in;
flat in int wedge_index;
#define WEDGE_HULL_DRAW
#include "wedge_term.glsl"
#include "fused_edges.glsl"
#include "fused_lists.glsl"
layout(location = 0) out float coverage;
void main() {
  vec3 p;
  if (!point_in_wedge(p)) discard;
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 lifted = lifted_receiver(p, pixel);
  int faces = front_faces(lifted);
  if (faces != 1 && faces != 2) discard;  // not a silhouette: DC does not change across it
  vec3 a = edge_a(), b = edge_b();
  vec3 witness = front_witness(faces);
  bool from_lifted = seen_from_lifted(p, a, b, witness);
  if (from_lifted) p = lifted;
  if (light_shape == LIGHT_SHAPE_RECT && !clip_edge_before_light(p, light_height(p, light_center), a, b))
    discard;
  float E = light_edge_term(p, a, b);
  if (E <= 0.0) discard;  // crosses none of the light: changes no sample's depth
  fused_list_push(pixel, fused_record(wedge_index, faces, from_lifted));
  fused_mark(pixel, edge_caster());
  coverage = -inner_side(p, a, b, witness) * E;
}
