// wedge-fused's wedges (docs/scenes.md section 10): one per potential silhouette edge of
// each caster for one light, that is every edge that is a silhouette from some point of
// the light, found by lutgen's own rule (lutgen/fused_coverage.h) so that `common-fused`
// and the GPU method see the same edges and the same casters.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lutgen/fused_casters.h"
#include "viewer/geometry/penumbra_wedges.h"

namespace wedge::viewer {

/// The record beside each Wedge, laid out for std430 (fused_edges.glsl).
struct FusedEdgeInfo {
  std::array<float, 4> other_witness{};  ///< third vertex of the face that runs b -> a
  /// (caster index over the whole scene, 1 when the caster has one layer, 0, 0).
  std::array<std::int32_t, 4> caster{};
};

static_assert(sizeof(FusedEdgeInfo) == 16 * gpu::layout::fused_info_vec4s,
              "FusedEdgeInfo must match fused_edges.glsl's std430 record");

/// A light's potential-silhouette wedges, mesh after mesh.
struct FusedWedges {
  std::vector<Wedge> wedges;  ///< witness: third vertex of the face that runs a -> b
  std::vector<FusedEdgeInfo> info;
  std::vector<size_t> first_of_mesh;  ///< mesh m's wedges: [first_of_mesh[m], [m + 1])
};

/// A caster's shadow-mesh vertices in lutgen's form (doubles of the stored floats).
std::vector<glm::dvec3> caster_vertices(const AssetMesh& mesh);

/// lutgen's casters of one shadow mesh, with the topology of the asset's own adjacency
/// (its edge records, whose quads the volumes extrude), never re-welded by position: a
/// pinch that repair split apart stays apart; the border edges of a mesh written open are
/// open edges. Throws InputError, naming the mesh, for an edge record that does not match
/// its faces.
std::vector<FusedCaster> asset_mesh_casters(const AssetMesh& mesh);

/// The wedges of every potential silhouette edge of every mesh of `asset` that the light
/// reaches (that has a loop table for it) for light `light_index`, a sphere or a
/// rectangle, hulls to `reach`; for a rectangle also the edges where its plane cuts a
/// caster (light_plane_cuts). Casters
/// are the meshes' connected components; one is of one layer when it is a convex solid. Throws
/// InputError for an open mesh, naming it.
FusedWedges fused_wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                                   const WedgeReach& reach);

}  // namespace wedge::viewer
