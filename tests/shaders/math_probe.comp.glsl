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

#define PROBE_DISK 0        // in (d0, a, b, -): out.x = disk_edge_term
#define PROBE_CAP 1         // in (d0, a, b, tan_cone): out.x = cap_edge_term
#define PROBE_SPHERE3D 2    // in (d0, a, b, -): out.x = table_edge_term
#define PROBE_AMA4D 3       // in (A, B): out.x = ama4d_edge_term
#define PROBE_PROJECTION 4  // in[2i] (p, radius), in[2i+1] (q, -): out (A, inside, -)
#define PROBE_EDGE_LINE 5   // in (A, B): out (d0, a, b, has a line)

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
  if (probe == PROBE_DISK) {
    result.x = disk_edge_term(x.x, x.y, x.z);
  } else if (probe == PROBE_CAP) {
    result.x = cap_edge_term(x.x, x.y, x.z, x.w);
  } else if (probe == PROBE_SPHERE3D) {
    result.x = table_edge_term(x.x, x.y, x.z);
  } else if (probe == PROBE_AMA4D) {
    result.x = ama4d_edge_term(x.xy, x.zw);
  } else if (probe == PROBE_PROJECTION) {
    vec4 fragment = inputs[2 * i], point = inputs[2 * i + 1];
    CommonPlane frame;
    bool inside = !common_plane_frame(fragment.xyz, light_center, fragment.w, frame);
    result = inside ? vec4(0.0, 0.0, 1.0, 0.0)
                    : vec4(project_to_common_plane(frame, point.xyz), 0.0, 0.0);
  } else if (probe == PROBE_EDGE_LINE) {
    EdgeLine line;
    bool ok = edge_line(x.xy, x.zw, line);
    result = ok ? vec4(line.d0, line.a, line.b, 1.0) : vec4(0.0);
  }
  outputs[i] = result;
}
