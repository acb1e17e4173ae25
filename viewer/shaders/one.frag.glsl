#version 450 core
// 1 where the stencil lets the pass through: a lit pixel of `hard`.
layout(location = 0) out float value;
void main() { value = 1.0; }
