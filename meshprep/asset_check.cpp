#include "meshprep/asset_check.h"

#include <cmath>

#include "core/errors.h"
#include "formats/adjacency.h"
#include "formats/shadow_mesh.h"
#include "meshprep/proxy_checks.h"
#include "meshprep/repair.h"
#include "meshprep/scene_build.h"
#include "meshprep/scene_tree.h"
#include "meshprep/shadow_bounds.h"

namespace wedge::meshprep {

namespace {

// Equal topology and normals, and positions within the stored quantization step.
bool same_shadow_mesh(const ShadowMeshData& derived, const ShadowMeshData& stored, double step) {
  if (derived.indices != stored.indices || derived.face_normals != stored.face_normals ||
      derived.positions.size() != stored.positions.size())
    return false;
  for (size_t v = 0; v < derived.positions.size(); ++v)
    for (int a = 0; a < 3; ++a)
      if (std::abs(double(derived.positions[v][a]) - double(stored.positions[v][a])) > step)
        return false;
  return true;
}

// A shadow proxy's render mesh is closed and bounds a volume, and no sample of it (its
// vertices and six points per face) lies inside the proxy: a lit render face inside the
// proxy would shadow itself (docs/shadow-lod.md).
template <typename Fail>
void check_shadow_proxy(const AssetMesh& mesh, const TriangleMesh& proxy, Fail&& fail) {
  TriangleMesh render;
  for (const auto& p : mesh.lod->render_positions) render.positions.push_back({p[0], p[1], p[2]});
  render.triangles = mesh.lod->render_triangles;
  const ClosureCheck closure = check_closure(render, false);
  if (!closure.closed || !closure.bounds_volume) {
    fail("its render mesh is open, not a 2-manifold, or does not bound a volume");
    return;
  }
  const size_t inside = render_samples_inside(render, proxy);
  if (inside > 0)
    fail(std::to_string(inside) + " samples of its render surface lie inside its shadow proxy");
}

void check_mesh(const AssetMesh& mesh, const SceneTree& tree, AssetCheck& out) {
  const std::string name = "mesh '" + mesh.name + "'";
  auto fail = [&](const std::string& what) { out.failures.push_back(name + ": " + what); };
  const TriangleMesh triangles = stored_mesh(mesh);
  Adjacency adjacency;
  try {
    adjacency = build_adjacency(triangles, name, !mesh.closed);
  } catch (const InputError& error) {
    fail(error.what());
    return;
  }
  if (adjacency.edges != mesh.edges || adjacency.face_edges != mesh.face_edges)
    fail("stored adjacency differs from the triangles'");
  if (!same_shadow_mesh(build_shadow_mesh(triangles, adjacency), mesh.shadow,
                        mesh.shadow_position_step))
    fail("stored shadow mesh differs from the one its triangles give");
  const auto& p = mesh.shadow.positions;
  const auto& idx = mesh.shadow.indices;
  for (size_t q = 3 * mesh.triangles.size(); q + 5 < idx.size(); q += 6) {
    ++out.quads;
    if (p[idx[q + 1]] != p[idx[q + 2]] || p[idx[q]] != p[idx[q + 5]]) {
      fail("edge quad " + std::to_string((q - 3 * mesh.triangles.size()) / 6) +
           " has non-zero area");
      break;
    }
  }
  if (const size_t flat = zero_area_face_count(triangles))
    fail(std::to_string(flat) +
         " faces have zero area as stored: they have no normal, so the extrusion of their "
         "edges is undefined");
  if (mesh.closed) {
    const ClosureCheck closure = check_closure(triangles, false);
    if (!closure.closed || !closure.bounds_volume)
      fail("marked closed, but it is open, not a 2-manifold, or does not bound a volume");
  }
  Aabb bounds;
  for (const auto& v : triangles.positions) bounds.add(v);
  if (!(bounds == mesh.bounds)) fail("stored bounds differ from its vertices'");
  if (mesh.tree_node >= tree.node_count() || tree.descend(0, mesh.bounds) != mesh.tree_node)
    fail("not in the tightest scene-tree node");
  if (mesh.lod && mesh.closed) check_shadow_proxy(mesh, triangles, fail);
}

}  // namespace

AssetCheck check_asset(const ShadowAsset& asset) {
  AssetCheck out;
  const SceneTree tree(asset.tree.bounds, asset.tree.leaf_size);
  if (tree.depth() != asset.tree.depth)
    out.failures.push_back("scene tree depth differs from its bounds and leaf size");
  for (const AssetMesh& mesh : asset.meshes) {
    ++out.meshes;
    check_mesh(mesh, tree, out);
  }
  if (!out.failures.empty()) return out;  // loops are only meaningful on sound meshes
  const SceneTree placed = scene_tree_of(asset);
  size_t next_table = 0;
  for (std::uint32_t l = 0; l < asset.lights.size(); ++l) {
    const AssetLight& light = asset.lights[l];
    for (SceneTree::Handle m :
         casters_in_range(placed, culling_light(light, light.effective_range))) {
      if (!asset.meshes[m].closed) continue;
      const std::string what =
          "loops of mesh '" + asset.meshes[m].name + "' for light '" + light.name + "'";
      if (next_table >= asset.loops.size()) {
        out.failures.push_back(what + ": missing");
        continue;
      }
      ++out.loop_tables;
      if (!(asset.loops[next_table++] == loop_table(asset.meshes[m], light, l, m)))
        out.failures.push_back(what + ": differ from the silhouette of the stored mesh");
    }
  }
  if (next_table != asset.loops.size())
    out.failures.push_back(std::to_string(asset.loops.size() - next_table) +
                           " loop tables for casters out of range");
  return out;
}

}  // namespace wedge::meshprep
