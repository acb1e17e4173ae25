#version 450 core
// wedge-fused's z-fail count into two targets at once (volume_count.frag.glsl's rule):
// DC(O) itself, added, for the sample pass, and the light's buffer, which it is taken off,
// so that no full-screen pass has to take it off after.
layout(location = 0) out float count;
layout(location = 1) out float taken_off;
void main() {
  count = gl_FrontFacing ? -1.0 : 1.0;
  taken_off = count;
}
