// wedge-fused's per-pixel lists of the edges that cross the light there (per-pixel linked
// lists: Yang, Hensley, Gruen and Thibieroz, "Real-Time Concurrent Linked List
// Construction on the GPU", EGSR 2010): the head of each pixel's list in an image (0 for
// none, else its first node + 1), the nodes (record, next node + 1) in one pool whose
// count each new node is taken from. A node past the capacity is counted but not written:
// wedge_fused.cpp reads the count back and renders the light again with a pool that holds
// it, so no list is ever cut short. Nothing here is `coherent`: a pass only writes them
// (atomics are coherent by themselves), the next only reads, after a memory barrier; the
// qualifier costs llvmpipe 7% of the wedge pass.
#include "interface.glsl"
layout(binding = IMAGE_UNIT_FUSED_HEADS, r32ui) uniform uimage2D fused_heads;
layout(binding = IMAGE_UNIT_FUSED_MARKS, r32ui) uniform uimage2D fused_marks;
layout(std430, binding = STORAGE_BUFFER_FUSED_NODES) buffer FusedNodes {
  uint fused_node_count;
  uint fused_node_capacity;
  uvec2 fused_nodes[];
};
// The complex pixels, each once, x + 65536 y.
layout(std430, binding = STORAGE_BUFFER_FUSED_COMPLEX) buffer FusedComplex {
  uint fused_complex_count;
  uint fused_complex_pixels[];
};

// A record: the wedge in the low 30 bits, and what the wedge pass decided for it at the
// pixel, so that the sample pass repeats no test that could round the other way: bit 30
// set where the edge was seen from the lifted point, bit 31 where its front face is
// b -> a (fused_edges.glsl).
const uint kFusedRecordWedge = (1u << 30) - 1u;
const uint kFusedRecordLifted = 1u << 30;
const uint kFusedRecordFaceBA = 1u << 31;

uint fused_record(int wedge, int faces, bool lifted) {
  return uint(wedge) | (lifted ? kFusedRecordLifted : 0u) | (faces == 2 ? kFusedRecordFaceBA : 0u);
}

// Puts `record` at the head of the pixel's list.
void fused_list_push(ivec2 pixel, uint record) {
  uint node = atomicAdd(fused_node_count, 1u);
  if (node >= fused_node_capacity) return;
  uint next = imageAtomicExchange(fused_heads, pixel, node + 1u);
  fused_nodes[node] = uvec2(record, next);
}

// The record of list node `link` (a head or a next: node + 1, not 0).
uint fused_list_record(uint link) { return fused_nodes[link - 1u].x; }

// The link after node `link` (0 at the end of the list).
uint fused_list_next(uint link) { return fused_nodes[link - 1u].y; }

// Marks the pixel with the caster (index, one layer) of an edge of its list, or as
// complex where a second caster, or a caster of more than one layer, crosses the light
// there: then samples are needed, and the fragment that first marks it complex puts it on
// the complex pixels' list. Elsewhere the visible fraction is exact without samples
// (lutgen/fused_coverage.h proves it).
void fused_mark(ivec2 pixel, ivec2 caster) {
  bool complex = caster.y == 0;
  if (!complex) {
    uint mark = uint(caster.x + 1);
    uint before = imageAtomicCompSwap(fused_marks, pixel, 0u, mark);
    complex = before != 0u && before != mark;
  }
  if (complex && imageAtomicExchange(fused_marks, pixel, uint(FUSED_COMPLEX)) != uint(FUSED_COMPLEX))
    fused_complex_pixels[atomicAdd(fused_complex_count, 1u)] = uint(pixel.x) | (uint(pixel.y) << 16);
}
