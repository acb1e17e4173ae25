#version 450 core
// Depth and stencil work only: the stencil passes of the shadow volumes and split halves.
void main() {}
