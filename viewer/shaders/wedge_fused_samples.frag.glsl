#version 450 core
// wedge-fused, pass 2 of 3, at complex pixels only: an edge that is a silhouette from p
// changes the depth of the light samples beyond it, DC(s) - DC(O) -= sigma_e, for s in the
// sector between O's rays through its endpoints and past its line (docs/scenes.md 10).
layout(early_fragment_tests) in;
flat in int wedge_index;
#include "wedge_term.glsl"
#include "fused_edges.glsl"
#include "light_samples.glsl"
#include "fused_counters.glsl"
layout(binding = IMAGE_UNIT_FUSED_MARKS, r32ui) uniform readonly uimage2D fused_marks;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (imageLoad(fused_marks, pixel).x != uint(FUSED_COMPLEX)) discard;
  vec3 p;
  if (!point_in_wedge(p)) discard;
  vec3 lifted = lifted_receiver(p);
  int faces = front_faces(wedge_index, lifted);
  if (faces != 1 && faces != 2) discard;
  vec3 a = wedges[wedge_index].a.xyz, b = wedges[wedge_index].b.xyz;
  vec3 witness = front_witness(wedge_index, faces);
  p = edge_viewpoint(p, lifted, a, b, witness);
  // Into the light's frame as the term of pass 1 projects (wedge_term.glsl): the common
  // plane of a sphere light, a rectangle's own plane.
  vec2 A, B, reference;  // O' in the light frame: samples and sides are taken from it
  if (light_shape == LIGHT_SHAPE_RECT) {
    float height = light_height(p, light_center);
    if (!(height > 0.0) || !clip_edge_towards_light(p, height, a, b) ||
        !clip_edge_before_light(p, height, a, b))
      discard;
    A = project_to_light_plane(p, height, light_center, a);
    B = project_to_light_plane(p, height, light_center, b);
    reference = project_to_light_plane(p, height, light_center, light_center + reference_offset);
  } else {
    CommonPlane frame;
    if (!common_plane_frame(p, light_center, light_radius, frame)) discard;
    if (!clip_edge_in_front(frame, a, b)) discard;
    A = project_to_common_plane(frame, a);
    B = project_to_common_plane(frame, b);
    reference = project_to_common_plane(frame, light_center + reference_offset);
  }
  if (A == B) discard;
  A -= reference;
  B -= reference;
  float sigma = inner_side(p, a, b, witness);
  // O's side of the line A -> B: cross(B - A, O - A).
  vec2 edge = B - A;
  float centre_side = edge.y * A.x - edge.x * A.y >= 0.0 ? 1.0 : -1.0;
  mat2 turn = pixel_rotation(gl_FragCoord.xy);
  int base = fused_base(pixel);
  int step = sigma > 0.0 ? -1 : 1;
  for (int word = 0; word < fused_words; ++word) {
    int sum = 0;
    for (int lane = 0; lane < 4; ++lane) {
      vec2 s = turn * fused_light_samples[word * 4 + lane] - reference;
      vec2 from_a = s - A;
      float sample_side = edge.x * from_a.y - edge.y * from_a.x;
      bool beyond = sample_side != 0.0 && (sample_side > 0.0 ? 1.0 : -1.0) != centre_side;
      bool between = (s.x * A.y - s.y * A.x > 0.0) != (s.x * B.y - s.y * B.x > 0.0);
      if (beyond && between) sum += step * (1 << (8 * lane));
    }
    if (sum != 0) atomicAdd(fused_counters[base + word], uint(sum));
  }
}
