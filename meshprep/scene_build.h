// A whole scene through meshprep: import, every caster prepared, the scene tree over
// them, and silhouette-loop tables for each static light and each caster in its range
// (thesis 5.4: only casters inside a light's sphere of influence cast shadows from it).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formats/adjacency.h"
#include "formats/scene_import.h"
#include "formats/shadow_asset.h"
#include "meshprep/caster.h"
#include "meshprep/scene_tree.h"
#include "meshprep/silhouette.h"

namespace wedge::meshprep {

/// Everything `meshprep build` can be told.
struct BuildOptions {
  ImportOptions import;
  CasterOptions casters;
  double leaf_size = 5;  ///< scene-tree leaf side, metres
  /// Static point lights added to every scene (--light), after the scene's own.
  std::vector<ImportedLight> lights;
  /// --shadow-lod: casters' tables from shadow proxies (docs/shadow-lod.md).
  ShadowLod shadow_lod;
  /// --cache: the folder of prepared casters (caster_cache.h); empty for none.
  std::filesystem::path cache;
  /// --ground: add a receiver plane under the scene (ground_plane.h).
  bool ground = false;
};

/// The loops of one caster for one light, in the asset's encoding.
struct LoopTableReport {
  std::string light, mesh;
  size_t loops = 0, convex_loops = 0, edges = 0;
};

/// What `meshprep build` reports for one scene.
struct SceneReport {
  std::string source;
  std::vector<CasterReport> casters;
  /// Receivers: meshes with castShadows false, and unclosable ones under --on-open skip.
  std::vector<std::string> skipped;
  /// The receivers among `skipped` that are there because --on-open skip kept them.
  std::vector<std::string> skipped_unclosable;
  std::vector<std::string> lights;
  /// Each light as built: position, radius and where the radius came from.
  std::vector<ImportedLight> light_details;
  std::vector<LoopTableReport> loop_tables;
  std::uint32_t tree_depth = 0;
  std::vector<std::string> warnings;
  /// Seconds per stage (encode and write are filled by the caller that writes the file).
  StageTimes times;
};

/// Builds the asset of the scene in `input`, its casters in parallel (in the calling TBB
/// arena; the asset is the same for any thread count). With `options.cache`, each caster
/// is read from the cache when its key is there, and stored there when it was prepared;
/// the asset is the same bytes either way. Every caster is tried; when any
/// fails, one InputError (exit 2) lists every failed mesh with its reason.
ShadowAsset build_scene(const std::filesystem::path& input, const BuildOptions& options,
                        SceneReport& report);

/// The tolerance field of mesh `index` under --shadow-lod `lod`, given the boxes of every
/// mesh of the scene: uniform for a fixed tolerance; for auto, the rule of lod_tolerance.h
/// over `lights` and the boxes of the other meshes (receivers and casters alike) that
/// can be the nearest to it (boxes_that_can_be_nearest).
LodTolerance caster_lod_tolerance(const ShadowLod& lod, const std::vector<Aabb>& boxes,
                                  size_t index, const std::vector<ImportedLight>& lights);

/// The asset's record of an imported light: a sphere as it is; a rectangle with its
/// frame and its PNG texture embedded (read, checked to decode, and hashed). Throws
/// InputError naming the texture when it cannot be read or decoded.
AssetLight asset_light(const ImportedLight& light);

/// An asset mesh's stored floats (widened exactly) and triangles, as meshprep's
/// algorithms take them.
TriangleMesh stored_mesh(const AssetMesh& mesh);

/// The scene tree of an asset, rebuilt from its stored bounds and leaf size with every
/// mesh inserted in order (handle = mesh index).
SceneTree scene_tree_of(const ShadowAsset& asset);

/// The loop table of `mesh` as seen from `light` (thesis 3.2.1, 4.4), with its bounds.
AssetLoops loop_table(const AssetMesh& mesh, const AssetLight& light, std::uint32_t light_index,
                      std::uint32_t mesh_index);

/// The loops of one asset mesh for any light position, at run time (moving lights in the
/// viewer): the mesh and its adjacency are prepared once, each query costs one exact
/// facing test per face plus a walk over the contour.
class RuntimeSilhouette {
 public:
  /// Prepares `mesh` (its stored floats, widened exactly, and its stored adjacency).
  explicit RuntimeSilhouette(const AssetMesh& mesh);
  /// The loops for a light at `light`, as find_silhouette gives them.
  Silhouette operator()(const std::array<double, 3>& light) const;

 private:
  TriangleMesh mesh_;
  Adjacency adjacency_;
};

}  // namespace wedge::meshprep
