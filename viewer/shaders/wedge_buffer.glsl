// The light's wedges: viewer/geometry/penumbra_wedges.h's Wedge record (LAYOUT_WEDGE_VEC4S vec4s, std430).
#include "interface.glsl"
struct Wedge {
  vec4 a, b, witness;
  vec4 hull[8];
  vec4 planes[6];
};
layout(std430, binding = STORAGE_BUFFER_WEDGES) readonly buffer Wedges { Wedge wedges[]; };
