// wedge-fused's light samples in the light's frame: lutgen/light_samples.h's
// disk_samples(K) for a sphere light, planar_light_samples(K) for a rectangle, uploaded
// from C++ (the same code `common-fused` uses), turned per pixel where the pattern says so.
#include "interface.glsl"
// In a storage buffer: read from a default-block uniform array, llvmpipe's sample pass
// saw wrong depths for samples past the 64th on a dense scan, where lutgen's agree.
layout(std430, binding = STORAGE_BUFFER_FUSED_SAMPLES) readonly buffer FusedSamples {
  vec2 fused_light_samples[];
};
uniform int fused_samples;
uniform int fused_pattern;

// The per-pixel turn of `--fused-pattern rotated`: interleaved gradient noise (Jimenez,
// "Next Generation Post Processing in Call of Duty: Advanced Warfare", SIGGRAPH 2014),
// whose neighbouring pixels differ by much, so a fixed pattern's bands become fine noise.
mat2 pixel_rotation(vec2 pixel) {
  if (fused_pattern != FUSED_ROTATED) return mat2(1.0);
  float angle = 6.28318530718 * fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
  float c = cos(angle), s = sin(angle);
  return mat2(c, s, -s, c);
}
