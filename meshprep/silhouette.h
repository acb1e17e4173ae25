// Silhouette loops of a closed mesh as seen from a point light (thesis 3.2.1 and 4.4;
// AAM03, docs/references.md section 4.1): the contour edges between lit and unlit faces, chained
// into closed loops that keep the lit faces on their left.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "formats/adjacency.h"
#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// One closed loop. Edge i runs from vertices[i] to vertices[(i + 1) % n].
struct SilhouetteLoop {
  std::vector<std::uint32_t> edges;
  std::vector<std::uint32_t> vertices;
  /// Convex as seen from the light: a simple polygon turning one way (the per-loop
  /// algorithm of thesis 4.4 needs this).
  bool convex = false;
};

/// The silhouette of a mesh for one light.
struct Silhouette {
  std::vector<std::uint8_t> front;  ///< per face, from front_facing_faces()
  std::vector<SilhouetteLoop> loops;
};

/// Finds the loops of `mesh` (closed, with `adjacency`) for a light at `light`.
///
/// Each contour edge is run in the direction of its lit face, so the lit region is on the
/// loop's left. Where four or more contour edges meet at a vertex, a loop arriving there
/// leaves by the first contour edge met when turning about the vertex through the lit
/// faces, starting from the lit face of the arriving edge. This traces the boundary of
/// the lit region; loops touch at such vertices but never cross, and the result depends
/// only on the mesh and the light. Loops start at their lowest-numbered edge and come in
/// order of that edge.
Silhouette find_silhouette(const TriangleMesh& mesh, const Adjacency& adjacency,
                           const std::array<double, 3>& light);

/// True when the closed polygon `loop`, seen from `light`, is convex: it lies in an open
/// hemisphere about the light, every turn has the same sign (exact predicate; straight
/// runs allowed), and it winds once.
bool loop_is_convex(const std::vector<std::array<double, 3>>& loop,
                    const std::array<double, 3>& light);

}  // namespace wedge::meshprep
