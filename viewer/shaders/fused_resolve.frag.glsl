#version 450 core
// wedge-fused, pass 3 of 3, full screen: the buffer holds 1 + sum sigma_e E_e; this takes
// DC(O) off it and, at complex pixels, adds the sampled mean excess max(DC(s_k) - 1, 0)
// (for DC >= 0, [DC = 0] = (1 - DC) + max(DC - 1, 0): docs/scenes.md section 10). It
// leaves the marks and the counters it read at 0 for the next light.
#include "interface.glsl"
#include "fused_counters.glsl"
layout(binding = TEXTURE_UNIT_CENTRE_COUNT) uniform sampler2D centre_count;
layout(binding = IMAGE_UNIT_FUSED_MARKS, r32ui) uniform coherent uimage2D fused_marks;
uniform int fused_samples;
layout(location = 0) out float coverage;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  int centre = int(round(texelFetch(centre_count, pixel, 0).x));
  uint mark = imageLoad(fused_marks, pixel).x;
  if (mark != 0u) imageStore(fused_marks, pixel, uvec4(0));
  float excess = 0.0;
  if (mark == uint(FUSED_COMPLEX)) {
    int base = fused_base(pixel);
    for (int word = 0; word < fused_words; ++word) {
      uint value = fused_counters[base + word];
      fused_counters[base + word] = 0u;
      // Balanced base-256 digits: each lane sign-extended, its value taken off before the
      // next (the words hold sum_k D_k 256^(k % 4) mod 2^32).
      for (int lane = 0; lane < 4; ++lane) {
        int digit = bitfieldExtract(int(value), 0, 8);
        value = (value - uint(digit)) >> 8;
        excess += float(max(centre + digit - 1, 0));
      }
    }
    excess /= float(fused_samples);
  }
  coverage = float(centre) - excess;  // blended as buffer - coverage
  if (coverage == 0.0) discard;
}
