#version 450 core
// wedge-loop's per-loop wedges, into the LoopBuffer: r the caster's volume count (its
// umbra, drawn before), g edges that saw the centre outside, b summed -sigma E, a wedge
// fragments that wrote.
layout(early_fragment_tests) in;
flat in int wedge_index;
#define WEDGE_HULL_DRAW
#include "wedge_term.glsl"
layout(location = 0) out vec4 loop_buffer;
void main() {
  float sigma;
  float E = wedge_term(sigma);
  loop_buffer = vec4(0.0, sigma < 0.0 ? 1.0 : 0.0, -sigma * E, 1.0);
}
