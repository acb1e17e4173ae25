#version 450 core
// wedge-fused's classification, full screen, after the wedge pass (docs/scenes.md
// section 10): a pixel whose list holds edges of two casters, or of a caster of more than
// one layer, stays (the stencil marks it for the sample pass); any other clears its list
// and is dropped, its answer already exact in the buffer. No colour is written.
#include "fused_lists.glsl"
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  uint head = imageLoad(fused_heads, pixel).x;
  if (head == 0u) discard;
  if (one_caster_of_one_layer(head)) {
    imageStore(fused_heads, pixel, uvec4(0));
    discard;
  }
}
