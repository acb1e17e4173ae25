#version 450 core
// Evaluates the viewer's shared GLSL math on a list of inputs, one invocation per input,
// for tests/viewer_shader_math_test.cpp to compare with the C++ it mirrors. The functions
// come from viewer/shaders/ through the same includes the wedge shaders use.
layout(local_size_x = 64) in;
#include "interface.glsl"
#include "common_plane.glsl"
#include "disk_edge_term.glsl"
#include "cap_edge_term.glsl"
#include "coverage_lookup.glsl"
#include "light_plane.glsl"
#include "textured_light_term.glsl"

// The probe kinds are MATH_PROBE_* of interface.def, which the test reads as
// gpu::math_probe.

layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
uniform int probe;
uniform int count;
uniform vec3 light_center;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= count) return;
  vec4 x = inputs[i];
  vec4 result = vec4(0.0);
  if (probe == MATH_PROBE_DISK) {
    result.x = disk_edge_term(x.x, x.y, x.z);
  } else if (probe == MATH_PROBE_CAP) {
    result.x = cap_edge_term(x.x, x.y, x.z, x.w);
  } else if (probe == MATH_PROBE_SPHERE3D) {
    result.x = table_edge_term(x.x, x.y, x.z);
  } else if (probe == MATH_PROBE_AMA4D) {
    result.x = ama4d_edge_term(x.xy, x.zw);
  } else if (probe == MATH_PROBE_AMA4D_SECTOR) {
    result.x = ama4d_sector_edge_term(x.xy, x.zw);
  } else if (probe == MATH_PROBE_RECT) {
    vec2 A = x.xy, B = x.zw;
    result.x = A != B && clip_edge_to_square(A, B) ? rect_edge_term(A, B) : 0.0;
  } else if (probe == MATH_PROBE_TEXTURED) {
    vec2 A = x.xy, B = x.zw;
    result.x = A != B && clip_edge_to_square(A, B) ? textured_edge_term(A, B) : 0.0;
  } else if (probe == MATH_PROBE_PROJECTION) {
    vec4 fragment = inputs[2 * i], point = inputs[2 * i + 1];
    CommonPlane frame;
    bool inside = !common_plane_frame(fragment.xyz, light_center, fragment.w, frame);
    result = inside ? vec4(0.0, 0.0, 1.0, 0.0)
                    : vec4(project_to_common_plane(frame, point.xyz), 0.0, 0.0);
  } else if (probe == MATH_PROBE_EDGE_LINE) {
    EdgeLine line;
    bool ok = edge_line(x.xy, x.zw, line);
    result = ok ? vec4(line.d0, line.a, line.b, 1.0) : vec4(0.0);
  }
  outputs[i] = result;
}
