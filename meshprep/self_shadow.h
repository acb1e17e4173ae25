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

/// For each vertex v of `caster` (closed, outward) and each light of `lights`, how near
/// behind a part of the surface that v moves the caster's own surface receives its
/// shadow: the least of
/// - as an occluder: the distance from v, and from the centroid of each face of v, along
///   the rays from the light's centre and from four points of its rim (at its radius,
///   across the axis) through that point, to a face the ray enters (one that faces the
///   ray's origin: a face the ray leaves through is in the point's umbra, where a moved
///   silhouette changes nothing) other than the point's own;
/// - as the occluder of a receiver: for each vertex and face centroid in penumbra (of its
///   rays to those five points of the light that are above its tangent plane, some meet
///   the caster and some do not), the distance to the first face each ray meets, given
///   to that face's corners. Receiver rays find the occluder of a point that no ray
///   through a corner or centroid reaches: a point on a face beside a concave vertex, or
///   under the middle of a long face.
/// Infinity where nothing bounds it. Flat, vertex-major: gaps[v * lights.size() + light].
/// The same for every thread count.
std::vector<double> self_shadow_gaps(const TriangleMesh& caster,
                                     const std::vector<LodLight>& lights);

}  // namespace wedge::meshprep
