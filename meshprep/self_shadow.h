// Where a caster's shadow falls on the caster itself (docs/shadow-lod.md section 1).
//
// The shadow LOD rule bounds a proxy's error on a receiver by the receiver's distance
// behind the silhouette point, g (lod_tolerance.h). The boxes of the other meshes give a
// lower bound on g for their shadows; a statue's own coils, spines and limbs receive its
// shadow too, a few centimetres behind the silhouette, where that bound says nothing.
// This measures g on the caster itself, by ray casting.
#pragma once

#include <vector>

#include "formats/mesh_import.h"
#include "meshprep/lod_tolerance.h"

namespace wedge::meshprep {

/// For each vertex v of `caster` (closed, outward) and each light of `lights`, how far
/// behind v, seen from the light, the caster's own surface next receives its light: the
/// least distance from v along the rays from the light's centre and from four points of
/// its rim (at its radius, across the axis from the centre to v) through v, to a face of
/// the caster that the ray enters (one that faces the ray's origin: a face the ray leaves
/// through is in v's umbra, where a moved silhouette changes nothing) and that is not one
/// of v's own faces. Infinity where no ray meets such a face. Flat, vertex-major:
/// gaps[v * lights.size() + light].
std::vector<double> self_shadow_gaps(const TriangleMesh& caster,
                                     const std::vector<LodLight>& lights);

}  // namespace wedge::meshprep
