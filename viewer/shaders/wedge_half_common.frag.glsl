#version 450 core
// wedge-loop's split halves: the shared wedge term, signed by the half. Early fragment
// tests: the stencil is zeroed for every fragment of the half, also those the shader
// discards (a late test would leave their count for the next wedge).
layout(early_fragment_tests) in;
uniform int wedge_index;
#include "wedge_term.glsl"
uniform float sign_of_half;  // +1 outer (adds), -1 inner (subtracts)
layout(location = 0) out float coverage;
void main() {
  float sigma;
  coverage = sign_of_half * wedge_term(sigma);
}
