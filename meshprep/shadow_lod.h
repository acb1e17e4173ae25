// Shadow LOD: the coarsest closed, outward 2-manifold inside a caster whose silhouette
// lies within a tolerance of the full mesh's (`meshprep build --shadow-lod`,
// docs/shadow-lod.md). Edge collapse with lazy costs (detail/lazy_collapse.h) over CGAL's
// Surface_mesh and its Garland-Heckbert plane quadrics (SIGGRAPH 1997), each collapse placed inside
// the current mesh as in Sander et al.'s progressive hulls ("Silhouette Clipping", SIGGRAPH 2000,
// section 3), so the proxy never covers a lit face of the render mesh.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "formats/mesh_import.h"
#include "meshprep/lod_tolerance.h"

namespace wedge::meshprep {

/// How far a proxy sinks below its render surface, as a share of the caster's box
/// diagonal, so that no shadow-volume cap ties with the lit surface in the depth test:
/// 2.5e-5 m for a 2 m statue, which a reversed-Z float depth buffer (a step of about
/// 6e-8 of the distance) resolves out to 400 m. The sink moves the silhouette as a
/// collapse does, outside the tolerance's budget, and a render point a fraction of a
/// millimetre from its occluder (a crease, a curl over the body) sees that: at 1e-4 it
/// was most of the proxy's own error on the armadillo's and the dragon's bodies.
inline constexpr double kProxyDepthMargin = 1e-5;

/// A caster's shadow proxy and how it was made.
struct ShadowProxy {
  TriangleMesh mesh;     ///< the proxy, positions exactly representable as floats
  size_t collapses = 0;  ///< edges collapsed (0: the proxy is the full mesh)
  double min_tolerance = 0, max_tolerance = 0;  ///< over the render mesh's vertices, metres
  /// Render vertices whose tolerance the caster's shadow on itself set (lower than the
  /// other meshes' boxes alone would).
  size_t self_shadowed = 0;
  int rounds = 0;  ///< simplifications run: one more for each that left faces crossing
  /// Wall seconds in the self-shadow rays, in the edge collapses of every round, and in
  /// the checks after each round with the sink (`meshprep build -v` shows where a slow
  /// simplification spends its time).
  double rays_seconds = 0, collapse_seconds = 0, check_seconds = 0;
};

/// Simplifies `full` (closed, outward, 2-manifold, float positions) into a proxy that:
/// - lies inside it: every collapse puts its vertex on the inner side of, or on, the plane
///   of every face around the edge (orientation tested exactly on the float position it
///   will be stored at), so each step's solid holds the next one's;
/// - keeps each render vertex within the tolerance `tolerance` gives it (the self
///   shadow's gaps included, meshprep/self_shadow.h) of the faces around where it was
///   merged: a collapse costs the largest such distance over its tolerance, and the first
///   over 1 ends the simplification (the Garland-Heckbert quadric only places the new
///   vertex);
/// - keeps the topology: CGAL's link condition refuses collapses that would make the
///   mesh non-manifold, and no face turns by more than 90 degrees (CGAL's
///   Bounded_normal_change_filter), so the faces keep their outward orientation;
/// - has no faces that cross and covers no render sample: a simplification that leaves
///   a crossing, a render vertex farther than its tolerance or a covered sample is run
///   again from the full mesh with the render vertices there kept, up to eight times,
///   after which the proxy is `full` itself (collapses 0).
/// Last, every proxy vertex sinks kProxyDepthMargin x the diagonal inward along its
/// normal (meshprep/proxy_sink.h), so the proxy lies within tolerance + that margin of
/// the render surface; a vertex whose sinking covers a render sample stays where it is.
/// The caller checks the proxy's closure and volume as after repair.
ShadowProxy simplify_inside(const TriangleMesh& full, const LodTolerance& tolerance);

}  // namespace wedge::meshprep
