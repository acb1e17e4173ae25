// wedge-fused's per-pixel depth changes DC(s_k) - DC(O): four signed 8-bit lanes per uint,
// sample k in lane k % 4 of word k / 4, `fused_words` words per pixel, rows of `frame_width`
// pixels. An edge adds its changes as one signed integer sum_k d_k 256^(k % 4) per word;
// integer addition in any order keeps the words equal to sum_k D_k 256^(k % 4) mod 2^32,
// whose balanced base-256 digits are the D_k while |D_k| <= 127.
#include "interface.glsl"
layout(std430, binding = STORAGE_BUFFER_FUSED_COUNTERS) coherent buffer FusedCounters {
  uint fused_counters[];
};
uniform int fused_words;
uniform int frame_width;

int fused_base(ivec2 pixel) { return (pixel.y * frame_width + pixel.x) * fused_words; }
