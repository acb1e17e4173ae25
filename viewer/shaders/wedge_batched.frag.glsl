#version 450 core
// wedge-batched: every wedge fragment adds -sigma_e E_e to the light's summed coverage.
// Early fragment tests: the depth test runs before the shader, which writes no depth.
layout(early_fragment_tests) in;
flat in int wedge_index;
#define WEDGE_HULL_DRAW
#include "wedge_term.glsl"
layout(location = 0) out float coverage;
void main() {
  float sigma;
  float E = wedge_term(sigma);
  coverage = -sigma * E;
}
