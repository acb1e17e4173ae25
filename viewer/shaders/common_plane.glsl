// The common-plane projection (docs/coverage.md section 6), as lutgen/projection.h does
// it in double: seen from fragment p, the light's silhouette is the unit disk in the
// plane through its centre normal to w = (c - p)/|c - p|, scaled by the tangent cone's
// radius rho = R D / sqrt(D^2 - R^2). Points project centrally from p onto that plane.
#include "basis.glsl"

struct CommonPlane {
  vec3 fragment, center;
  vec3 w, u, v;    // (u, v, w) right-handed
  float distance;  // D = |c - p|
  float rho;
};

// The frame for fragment p; false when p lies inside the light (D <= R).
bool common_plane_frame(vec3 p, vec3 center, float radius, out CommonPlane frame) {
  vec3 to_light = center - p;
  frame.fragment = p;
  frame.center = center;
  frame.distance = length(to_light);
  if (!(frame.distance > radius)) return false;
  frame.w = to_light / frame.distance;
  orthonormal_basis(frame.w, frame.u, frame.v);
  frame.rho = radius * frame.distance / sqrt((frame.distance - radius) * (frame.distance + radius));
  return true;
}

// How far in front of p (along w) a point lies.
float depth_in_front(CommonPlane frame, vec3 q) { return dot(q - frame.fragment, frame.w); }

// Clips the segment [a, b] to depth >= 1e-6 D in front of p: geometry behind the
// fragment cannot occlude it and cannot be projected centrally (lutgen's clip_in_front,
// whose 1e-9 suits double; a vertex there projects far outside the light either way).
// False when nothing is left.
bool clip_edge_in_front(CommonPlane frame, inout vec3 a, inout vec3 b) {
  float near = 1e-6 * frame.distance;
  float da = depth_in_front(frame, a), db = depth_in_front(frame, b);
  if (da <= near && db <= near) return false;
  if (da < near) a = mix(a, b, (near - da) / (db - da));
  if (db < near) b = mix(b, a, (near - db) / (da - db));
  return true;
}

// The unit-disk light-frame coordinates of q (in front of p), O at the origin.
vec2 project_to_common_plane(CommonPlane frame, vec3 q) {
  vec3 ray = q - frame.fragment;
  vec3 on_plane = ray * (frame.distance / dot(ray, frame.w));
  vec3 offset = on_plane - (frame.center - frame.fragment);
  return vec2(dot(offset, frame.u), dot(offset, frame.v)) / frame.rho;
}

// The line through A and B seen from O (lutgen/edge_line.h): distance d0 = |A x B| /
// |B - A| (symmetric in A and B, accurate with one endpoint near O), the endpoints'
// positions a, b along the unit direction from the foot F.
struct EdgeLine {
  float d0, a, b;
  vec2 foot, direction;
};

// False when A == B (no line).
bool edge_line(vec2 A, vec2 B, out EdgeLine line) {
  vec2 along = B - A;
  float len = length(along);
  if (len == 0.0) return false;
  line.direction = along / len;
  line.d0 = abs(A.x * B.y - A.y * B.x) / len;
  line.a = dot(A, line.direction);
  line.b = dot(B, line.direction);
  line.foot = A - line.a * line.direction;
  return true;
}
