#version 450 core
// `hard`'s lit pixels: 1 where the stencil lets the pass through (no volume holds the
// pixel's point) and its surface, on the side the eye sees, faces the light's centre;
// else 0. A face turned from the light is dark whatever the volumes count: the count
// darkens it only when the shadow mesh is the render mesh, and a shadow proxy (meshprep
// --shadow-lod) lies inside it, so a face past the terminator whose ray to the light
// crosses only the caster's skin, thinner than the proxy's tolerance, is in no volume.
#include "interface.glsl"
#include "seen_surface.glsl"
uniform vec3 light_center;
layout(location = 0) out float value;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 p = seen_point(pixel);
  value = 1.0;
  if (isnan(p.x)) return;
  vec3 n = seen_normal(pixel, p);
  if (dot(n, n) == 0.0) return;  // a surface with no normal
  value = dot(n, light_center - p) > 0.0 ? 1.0 : 0.0;
}
