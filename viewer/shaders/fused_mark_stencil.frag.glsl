#version 450 core
// wedge-fused, between passes 1 and 2, full screen: stencil 1 where the pixel is complex,
// so the sample pass's early stencil test drops every other fragment before it is shaded.
#include "interface.glsl"
layout(binding = IMAGE_UNIT_FUSED_MARKS, r32ui) uniform readonly uimage2D fused_marks;
void main() {
  if (imageLoad(fused_marks, ivec2(gl_FragCoord.xy)).x != uint(FUSED_COMPLEX)) discard;
}
