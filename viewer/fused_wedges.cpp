#include "viewer/fused_wedges.h"

#include <optional>

#include "core/errors.h"
#include "lutgen/fused_coverage.h"
#include "viewer/asset_planar_light.h"

namespace wedge::viewer {

namespace {

glm::dvec3 vec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

std::array<float, 4> point4(const glm::dvec3& p) {
  return {float(p.x), float(p.y), float(p.z), 1.0f};
}

}  // namespace

FusedWedges fused_wedges_for_light(const ShadowAsset& asset, std::uint32_t light_index,
                                   const WedgeReach& reach) {
  const AssetLight& light = asset.lights[light_index];
  const SphereLight sphere{{light.position[0], light.position[1], light.position[2]}, light.radius};
  const std::optional<PlanarLight> planar =
      light.shape == "rect" ? std::optional<PlanarLight>(planar_frame_of(light)) : std::nullopt;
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
    Scene triangles;
    for (const auto& t : mesh.triangles)
      triangles.mesh_triangles.push_back(
          {vec(mesh.positions[t[0]]), vec(mesh.positions[t[1]]), vec(mesh.positions[t[2]])});
    std::vector<FusedCaster> casters;
    try {
      casters = fused_casters(triangles);
    } catch (const InputError& error) {
      throw InputError("wedge-fused: mesh " + mesh.name + ": " + error.what());
    }
    for (const FusedCaster& caster : casters) {
      for (const FusedEdge& edge : caster.edges) {
        if (!(planar ? potential_silhouette(edge, *planar) : potential_silhouette(edge, sphere)))
          continue;
        result.wedges.push_back(edge_wedge(light, edge.a, edge.b, edge.witness[0], reach));
        FusedEdgeInfo info;
        info.other_witness = point4(edge.witness[1]);
        info.caster = {caster_index, caster.one_layer ? 1 : 0, 0, 0};
        result.info.push_back(info);
      }
      ++caster_index;
    }
  }
  result.first_of_mesh.push_back(result.wedges.size());
  return result;
}

}  // namespace wedge::viewer
