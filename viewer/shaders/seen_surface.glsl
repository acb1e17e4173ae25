// The geometry pass's surface at a pixel as the eye sees it, for the full-screen and clip
// passes: the point, and the flat normal turned to the eye's side (a receiver seen from
// below is lit, or not, on that side).
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
layout(binding = TEXTURE_UNIT_NORMALS) uniform sampler2D normals;
uniform vec3 eye;

// The pixel's surface point; NaN where nothing is hit.
vec3 seen_point(ivec2 pixel) { return texelFetch(positions, pixel, 0).xyz; }

// The unit normal at `p`, the pixel's point, on the side the eye sees; zero where the
// surface has none.
vec3 seen_normal(ivec2 pixel, vec3 p) {
  vec3 n = texelFetch(normals, pixel, 0).xyz;
  if (dot(n, n) == 0.0) return n;
  n = normalize(n);
  return dot(n, eye - p) < 0.0 ? -n : n;
}
