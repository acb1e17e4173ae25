#version 450 core
// z-fail counting into a float buffer: back faces behind the surface add 1, front faces
// behind it take 1 away (to be subtracted from the intensity buffer).
layout(location = 0) out float count;
void main() { count = gl_FrontFacing ? -1.0 : 1.0; }
