#version 450 core
// wedge-fused's last pass, full screen: the buffer holds 1 + sum sigma_e E_e (plus the
// samples' excess where layers overlap); this takes the volumes' count DC(O) off it.
#include "interface.glsl"
layout(binding = TEXTURE_UNIT_CENTRE_COUNT) uniform sampler2D centre_count;
layout(location = 0) out float coverage;
void main() {
  coverage = round(texelFetch(centre_count, ivec2(gl_FragCoord.xy), 0).x);  // buffer - coverage
  if (coverage == 0.0) discard;
}
