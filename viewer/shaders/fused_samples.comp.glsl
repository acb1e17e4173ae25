#version 450 core
// wedge-fused's sample pass, one invocation per complex pixel (docs/scenes.md section 10):
// the light samples' depths DC(s_k) = DC(O) + the changes of the edges in the pixel's
// list, and the visible fraction they give with the exact mean DC, which the light's
// buffer holds as 1 - mean DC, as its control (lutgen's regression estimator).
layout(local_size_x = 64) in;
#define WEDGE_TERM_COMPUTE
int wedge_index;  // the list node's edge, which wedge_term.glsl's functions read
#include "wedge_term.glsl"
#include "fused_edges.glsl"
#include "light_samples.glsl"
#include "fused_lists.glsl"
layout(binding = TEXTURE_UNIT_CENTRE_COUNT) uniform sampler2D centre_count;
layout(binding = IMAGE_UNIT_FUSED_INTENSITY, r32f) uniform image2D intensity;

// Samples are taken eight at a time, their depth changes in two vectors: the list is
// walked once per eight samples, with no array. (A private array of the changes of every sample,
// indexed per sample, came out wrong in llvmpipe where the invocations of a work group
// walk lists of different lengths: at 128 samples, on a dense scan's floor, a sixth of
// the complex pixels saw depths that lutgen's common-fused, the same rule in double,
// does not.)
int first_sample;  // the first of the eight samples

// How one point of the pixel (its surface point, or the point lifted off it) sees the
// light, the same for every edge of its list: the light's frame and O' in it.
struct PointView {
  vec3 p;
  bool sees;          // outside a sphere light, or on a rectangle's lit side
  CommonPlane frame;  // a sphere light's common plane
  float height;       // a rectangle's height over p
  vec2 reference;     // O' in the light frame: samples and sides are taken from it
};

PointView point_view(vec3 p) {
  PointView view;
  view.p = p;
  view.height = 0.0;
  view.reference = vec2(0.0);
  if (light_shape == LIGHT_SHAPE_RECT) {
    view.height = light_height(p, light_center);
    view.sees = view.height > 0.0;
    if (view.sees)
      view.reference =
          project_to_light_plane(p, view.height, light_center, light_center + reference_offset);
  } else {
    view.sees = common_plane_frame(p, light_center, light_radius, view.frame);
    if (view.sees)
      view.reference = project_to_common_plane(view.frame, light_center + reference_offset);
  }
  return view;
}

// The changes of the edge of list record `record`, a silhouette from the pixel's point as
// the wedge pass saw it, for samples first_sample .. + 7 (low: the first four): DC(s) - DC(O) -= sigma_e for the
// samples s in the sector between O's rays through its endpoints, past its line, in the
// light's frame as the term projects (wedge_term.glsl): the common plane of a sphere
// light, a rectangle's own plane.
void add_depth_changes(uint record, PointView surface, PointView lifted, mat2 turn,
                       inout ivec4 low, inout ivec4 high) {
  wedge_index = int(record & kFusedRecordWedge);
  PointView view = (record & kFusedRecordLifted) != 0u ? lifted : surface;
  if (!view.sees) return;
  vec3 a = edge_a(), b = edge_b();
  vec3 witness = front_witness((record & kFusedRecordFaceBA) != 0u ? 2 : 1);
  vec2 A, B;
  if (light_shape == LIGHT_SHAPE_RECT) {
    if (!clip_edge_towards_light(view.p, view.height, a, b) ||
        !clip_edge_before_light(view.p, view.height, a, b))
      return;
    A = project_to_light_plane(view.p, view.height, light_center, a);
    B = project_to_light_plane(view.p, view.height, light_center, b);
  } else {
    if (!clip_edge_in_front(view.frame, a, b)) return;
    A = project_to_common_plane(view.frame, a);
    B = project_to_common_plane(view.frame, b);
  }
  if (A == B) return;
  A -= view.reference;
  B -= view.reference;
  int step = inner_side(view.p, a, b, witness) > 0.0 ? -1 : 1;
  // O's side of the line A -> B: cross(B - A, O - A).
  vec2 edge = B - A;
  float centre_side = edge.y * A.x - edge.x * A.y >= 0.0 ? 1.0 : -1.0;
  for (int k = 0; k < 8; ++k) {
    vec2 s = turn * fused_light_samples[first_sample + k] - view.reference;
    vec2 from_a = s - A;
    float sample_side = edge.x * from_a.y - edge.y * from_a.x;
    bool beyond = sample_side != 0.0 && (sample_side > 0.0 ? 1.0 : -1.0) != centre_side;
    bool between = (s.x * A.y - s.y * A.x > 0.0) != (s.x * B.y - s.y * B.x > 0.0);
    if (beyond && between) {
      if (k < 4)
        low[k] += step;
      else
        high[k - 4] += step;
    }
  }
}

void main() {
  if (gl_GlobalInvocationID.x >= fused_complex_count) return;
  uint listed = fused_complex_pixels[gl_GlobalInvocationID.x];
  ivec2 pixel = ivec2(listed & 0xffffu, listed >> 16);
  int centre = int(round(texelFetch(centre_count, pixel, 0).x));
  vec3 surface_point = texelFetch(positions, pixel, 0).xyz;
  PointView surface = point_view(surface_point);
  PointView lifted = point_view(lifted_receiver(surface_point, pixel));
  mat2 turn = pixel_rotation(vec2(pixel) + 0.5);  // the pixel's centre, as gl_FragCoord
  // The samples' moments, exact integers held in doubles: sums of DC, [DC <= 0], DC^2 and
  // DC [DC <= 0].
  dvec4 sums = dvec4(0.0);
  for (first_sample = 0; first_sample < fused_samples; first_sample += 8) {
    ivec4 low = ivec4(0), high = ivec4(0);
    for (uint link = imageLoad(fused_heads, pixel).x; link != 0u; link = fused_list_next(link))
      add_depth_changes(fused_list_record(link), surface, lifted, turn, low, high);
    for (int k = 0; k < 8; ++k) {
      double depth = double(centre + (k < 4 ? low[k] : high[k - 4]));
      double lit = depth <= 0.0 ? 1.0 : 0.0;
      sums += dvec4(depth, lit, depth * depth, depth * lit);
    }
  }
  // lutgen's regression estimator (sampled_visible, FusedRule::regression): the share of
  // samples at depth 0, less the least-squares slope of that share on DC times the
  // samples' error in mean DC, whose exact value 1 - buffer the wedge pass left.
  double samples = double(fused_samples);
  double mean_depth = 1.0 - double(imageLoad(intensity, pixel).x);
  double mean_sampled = sums.x / samples, mean_lit = sums.y / samples;
  double variance = sums.z - sums.x * mean_sampled, covariance = sums.w - sums.x * mean_lit;
  // One depth over all samples gives no slope: -1 where they are lit or in one layer.
  double slope = variance > 0.0 ? covariance / variance : (mean_sampled <= 1.0 ? -1.0 : 0.0);
  imageStore(intensity, pixel, vec4(float(mean_lit - slope * (mean_sampled - mean_depth))));
}
