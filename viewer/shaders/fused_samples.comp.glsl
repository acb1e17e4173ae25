#version 450 core
// wedge-fused's sample pass, one invocation per complex pixel (docs/scenes.md section 10):
// the light samples' depths DC(s_k) = DC(O) + the changes of the edges in the pixel's
// list, and their mean excess max(DC(s_k) - 1, 0) added to the light's buffer (for
// DC >= 0, [DC = 0] = (1 - DC) + max(DC - 1, 0), whose linear part the buffer holds).
layout(local_size_x = 64) in;
#define WEDGE_TERM_COMPUTE
int wedge_index;  // the list node's edge, which wedge_term.glsl's functions read
#include "wedge_term.glsl"
#include "fused_edges.glsl"
#include "light_samples.glsl"
#include "fused_lists.glsl"
layout(binding = TEXTURE_UNIT_CENTRE_COUNT) uniform sampler2D centre_count;
layout(binding = IMAGE_UNIT_FUSED_INTENSITY, r32f) uniform image2D intensity;

int depth_change[FUSED_MAX_SAMPLES];  // DC(s_k) - DC(O), summed over the list

// Adds the changes of the edge of list record `record`, a silhouette from the pixel's
// point as the wedge pass saw it: DC(s) - DC(O) -= sigma_e for the samples s in the sector
// between O's rays through its endpoints, past its line, in the light's frame as the term
// projects (wedge_term.glsl): the common plane of a sphere light, a rectangle's own plane.
void add_depth_changes(uint record, vec3 surface, vec3 lifted, mat2 turn) {
  wedge_index = int(record & kFusedRecordWedge);
  vec3 p = (record & kFusedRecordLifted) != 0u ? lifted : surface;
  vec3 a = edge_a(), b = edge_b();
  vec3 witness = front_witness((record & kFusedRecordFaceBA) != 0u ? 2 : 1);
  vec2 A, B, reference;  // O' in the light frame: samples and sides are taken from it
  if (light_shape == LIGHT_SHAPE_RECT) {
    float height = light_height(p, light_center);
    if (!(height > 0.0) || !clip_edge_towards_light(p, height, a, b) ||
        !clip_edge_before_light(p, height, a, b))
      return;
    A = project_to_light_plane(p, height, light_center, a);
    B = project_to_light_plane(p, height, light_center, b);
    reference = project_to_light_plane(p, height, light_center, light_center + reference_offset);
  } else {
    CommonPlane frame;
    if (!common_plane_frame(p, light_center, light_radius, frame)) return;
    if (!clip_edge_in_front(frame, a, b)) return;
    A = project_to_common_plane(frame, a);
    B = project_to_common_plane(frame, b);
    reference = project_to_common_plane(frame, light_center + reference_offset);
  }
  if (A == B) return;
  A -= reference;
  B -= reference;
  int step = inner_side(p, a, b, witness) > 0.0 ? -1 : 1;
  // O's side of the line A -> B: cross(B - A, O - A).
  vec2 edge = B - A;
  float centre_side = edge.y * A.x - edge.x * A.y >= 0.0 ? 1.0 : -1.0;
  for (int k = 0; k < fused_samples; ++k) {
    vec2 s = turn * fused_light_samples[k] - reference;
    vec2 from_a = s - A;
    float sample_side = edge.x * from_a.y - edge.y * from_a.x;
    bool beyond = sample_side != 0.0 && (sample_side > 0.0 ? 1.0 : -1.0) != centre_side;
    bool between = (s.x * A.y - s.y * A.x > 0.0) != (s.x * B.y - s.y * B.x > 0.0);
    if (beyond && between) depth_change[k] += step;
  }
}

void main() {
  if (gl_GlobalInvocationID.x >= fused_complex_count) return;
  uint listed = fused_complex_pixels[gl_GlobalInvocationID.x];
  ivec2 pixel = ivec2(listed & 0xffffu, listed >> 16);
  int centre = int(round(texelFetch(centre_count, pixel, 0).x));
  vec3 surface = texelFetch(positions, pixel, 0).xyz;
  vec3 lifted = lifted_receiver(surface, pixel);
  mat2 turn = pixel_rotation(vec2(pixel) + 0.5);  // the pixel's centre, as gl_FragCoord
  for (int k = 0; k < fused_samples; ++k) depth_change[k] = 0;
  for (uint link = imageLoad(fused_heads, pixel).x; link != 0u; link = fused_list_next(link))
    add_depth_changes(fused_list_record(link), surface, lifted, turn);
  float excess = 0.0;
  for (int k = 0; k < fused_samples; ++k) excess += float(max(centre + depth_change[k] - 1, 0));
  imageStore(intensity, pixel, imageLoad(intensity, pixel) + excess / float(fused_samples));
}
