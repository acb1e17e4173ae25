// Planar lights (docs/scenes.md section 9), as lutgen/planar_light.cpp and
// lutgen/planar_methods.cpp do them in double: silhouette vertices projected centrally
// from the fragment p onto the light's plane, in its square frame (x, y) in [-1, 1]^2;
// the edge clipped to the square along its line; and the uniform rectangle's exact E =
// sigma (S - T), S the square's area swept between the rays to A and B and T the signed
// triangle (O, A, B), both over the square's area 4 (docs/tables.md section 3).
#include "pi.glsl"
uniform vec3 light_u, light_v;  // unit, orthogonal; it emits towards -(u x v)
uniform vec2 light_half_size;

vec3 light_emission() { return -cross(light_u, light_v); }

// p's height above the light's plane on its lit side; <= 0 on the unlit side.
float light_height(vec3 p, vec3 center) { return dot(p - center, light_emission()); }

// Clips [a, b] to the part in front of p, towards the light (lutgen clips at 1e-9 of the
// height in double; 1e-6 suits float, and such a vertex projects far outside the light
// either way). False when nothing is left.
bool clip_edge_towards_light(vec3 p, float height, inout vec3 a, inout vec3 b) {
  vec3 towards = -light_emission();
  float near = 1e-6 * height;
  float da = dot(a - p, towards), db = dot(b - p, towards);
  if (da <= near && db <= near) return false;
  if (da < near) a = mix(a, b, (near - da) / (db - da));
  if (db < near) b = mix(b, a, (near - db) / (da - db));
  return true;
}

// Clips [a, b] to the part before the light's plane as seen from p (wedge-fused: beyond
// the plane a caster occludes nothing; lutgen clips loops there too), with 1e-5 of the
// height to spare, so that an edge in the plane itself (where the plane cuts a caster)
// stays. False when nothing is left.
bool clip_edge_before_light(vec3 p, float height, inout vec3 a, inout vec3 b) {
  vec3 towards = -light_emission();
  float far = height * (1.0 + 1e-5);
  float da = dot(a - p, towards), db = dot(b - p, towards);
  if (da > far && db > far) return false;
  if (da > far) a = mix(a, b, (da - far) / (da - db));
  if (db > far) b = mix(b, a, (db - far) / (db - da));
  return true;
}

// The light-frame point where the ray from p through q (in front of p) meets the plane.
vec2 project_to_light_plane(vec3 p, float height, vec3 center, vec3 q) {
  vec3 ray = q - p;
  vec3 hit = p + ray * (height / dot(ray, -light_emission()));
  return vec2(dot(hit - center, light_u) / light_half_size.x,
              dot(hit - center, light_v) / light_half_size.y);
}

// Clips A and B along their line to the chord it cuts from the square (which leaves E as
// it is, docs/coverage.md section 1). False when the line misses the square. The line runs
// from the endpoint nearer the square: the other may lie a million half-sizes away (an
// endpoint at p's own height, clipped just in front of p), where start + t d would cancel
// every digit of float that says where the chord lies.
bool clip_edge_to_square(inout vec2 A, inout vec2 B) {
  bool from_b = dot(B, B) < dot(A, A);
  vec2 start = from_b ? B : A;
  vec2 d = (from_b ? A : B) - start;
  float enter = -3.0e38, leave = 3.0e38;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (abs(start[axis]) > 1.0) return false;
      continue;
    }
    float t0 = (-1.0 - start[axis]) / d[axis], t1 = (1.0 - start[axis]) / d[axis];
    enter = max(enter, min(t0, t1));
    leave = min(leave, max(t0, t1));
  }
  if (enter > leave) return false;
  vec2 near_end = start + clamp(0.0, enter, leave) * d;
  vec2 far_end = start + clamp(1.0, enter, leave) * d;
  A = from_b ? far_end : near_end;
  B = from_b ? near_end : far_end;
  return true;
}

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// The first corner of the square strictly counter-clockwise of boundary point `current`:
// corners sit at pi/4 + k pi/2; where the float angle lands on the wrong side of a
// corner, the cross product moves on to the next.
vec2 next_corner(vec2 current) {
  float k = floor((atan(current.y, current.x) + 0.25 * kPi) / (0.5 * kPi));
  float angle = (k + 0.5) * 0.5 * kPi;
  vec2 corner = vec2(cos(angle) > 0.0 ? 1.0 : -1.0, sin(angle) > 0.0 ? 1.0 : -1.0);
  if (cross2(current, corner) <= 0.0) corner = vec2(-corner.y, corner.x);
  return corner;
}

// The square's area swept counter-clockwise from ray `from` to ray `to` (at most pi
// apart), over its whole area: the fan of triangles from O along the square's boundary,
// turning at each corner the sweep passes (at most two).
float square_sector(vec2 from, vec2 to) {
  vec2 current = from / max(abs(from.x), abs(from.y));
  vec2 last = to / max(abs(to.x), abs(to.y));
  float area = 0.0;
  for (int step = 0; step < 3; ++step) {
    vec2 corner = next_corner(current);
    if (!(cross2(corner, last) > 0.0)) break;
    area += cross2(current, corner);
    current = corner;
  }
  area += cross2(current, last);
  return area / 8.0;  // triangles are cross / 2, the square's area is 4
}

// The uniform rectangle's E for endpoints already clipped to the square.
float rect_edge_term(vec2 A, vec2 B) {
  if (A == vec2(0.0) || B == vec2(0.0)) return 0.0;
  // cross = 0 with O between A and B takes the counter-clockwise side, the half-plane
  // right of A->B, as the limiting values say.
  bool counter_clockwise = cross2(A, B) >= 0.0;
  float swept = counter_clockwise ? square_sector(A, B) : -square_sector(B, A);
  float difference = swept - cross2(A, B) / 8.0;
  return max(0.0, counter_clockwise ? difference : -difference);
}
