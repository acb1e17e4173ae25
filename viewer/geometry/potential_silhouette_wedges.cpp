#include "viewer/geometry/potential_silhouette_wedges.h"

#include <glm/geometric.hpp>
#include <optional>

#include "core/errors.h"
#include "lutgen/asset_planar_light.h"

namespace wedge::viewer {

std::vector<glm::dvec3> caster_vertices(const AssetMesh& mesh) {
  std::vector<glm::dvec3> vertices;
  vertices.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) vertices.push_back(vec(p));
  return vertices;
}

std::vector<FusedCaster> asset_mesh_casters(const AssetMesh& mesh) {
  std::vector<MeshEdge> edges;
  edges.reserve(mesh.edges.size());
  for (const EdgeRecord& record : mesh.edges) {
    // A mesh written open (--on-open open) has border edges of one face, f0.
    const std::uint32_t f1 = record.f1 == kNoFace ? kNoMeshFace : record.f1;
    if (record.f1 == kNoFace)
      edges.push_back(record.f0_forward ? MeshEdge{record.v0, record.v1, record.f0, f1}
                                        : MeshEdge{record.v1, record.v0, record.f0, f1});
    else
      edges.push_back(record.f0_forward ? MeshEdge{record.v0, record.v1, record.f0, f1}
                                        : MeshEdge{record.v0, record.v1, f1, record.f0});
  }
  try {
    return fused_mesh_casters(caster_vertices(mesh), mesh.triangles, edges);
  } catch (const InputError& error) {
    throw InputError("wedge-fused: mesh " + mesh.name + ": " + error.what());
  }
}

FusedWedges fused_wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                                   const WedgeReach& reach) {
  const AssetLight& light = asset.lights[light_index];
  const SphereLight sphere{{light.position[0], light.position[1], light.position[2]}, light.radius};
  const std::optional<PlanarLight> planar = light.shape == AssetLightShape::rect
                                                ? std::optional<PlanarLight>(planar_frame_of(light))
                                                : std::nullopt;
  // meshprep writes a loop table for each caster that the light reaches (the asset's
  // culling_light): the others cast nothing from it.
  std::vector<bool> reached(asset.meshes.size(), false);
  for (const AssetLoops& table : asset.loops)
    if (table.light == light_index) reached[table.mesh] = true;
  FusedWedges result;
  std::int32_t caster_index = 0;
  for (size_t m = 0; m < asset.meshes.size(); ++m) {
    const AssetMesh& mesh = asset.meshes[m];
    result.first_of_mesh.push_back(result.wedges.size());
    if (!reached[m]) continue;
    const std::vector<FusedCaster> casters = asset_mesh_casters(mesh);
    for (const FusedCaster& caster : casters) {
      const auto add = [&](const FusedEdge& edge, bool on_the_light) {
        FusedEdge kept = edge;
        // Beyond a planar light's plane an edge occludes nothing from any receiver, and its
        // hull must hold the receivers of the part before it; an edge in the plane (a cut)
        // stays.
        if (planar && !clip_segment(kept.a, kept.b, [&](glm::dvec3 q) {
              return glm::dot(q - planar->center, planar->emission());
            }))
          return;
        result.wedges.push_back(on_the_light && !reach.receivers.empty()
                                    ? box_wedge(kept.a, kept.b, kept.witness[0], reach.receivers)
                                    : edge_wedge(light, kept.a, kept.b, kept.witness[0], reach));
        FusedEdgeInfo info;
        info.other_witness = point4(kept.witness[1]);
        info.caster = {caster_index, caster.one_layer ? 1 : 0, 0, 0};
        result.info.push_back(info);
      };
      for (const FusedEdge& edge : caster.edges)
        if (planar ? potential_silhouette(edge, *planar) : potential_silhouette(edge, sphere))
          add(edge, false);
      // Where the light's plane cuts the caster (lutgen's light_plane_cuts).
      if (planar)
        for (const FusedEdge& cut : light_plane_cuts(caster, *planar)) add(cut, true);
      ++caster_index;
    }
  }
  result.first_of_mesh.push_back(result.wedges.size());
  return result;
}

}  // namespace wedge::viewer
