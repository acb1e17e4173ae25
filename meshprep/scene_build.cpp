#include "meshprep/scene_build.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <mutex>
#include <optional>
#include <utility>

#include "core/errors.h"
#include "core/file_io.h"
#include "core/progress.h"
#include "core/sha256.h"
#include "formats/adjacency.h"
#include "formats/light_texture.h"
#include "meshprep/caster_cache.h"
#include "meshprep/ground_plane.h"
#include "meshprep/light_placement.h"
#include "meshprep/scene_tree.h"
#include "meshprep/shadow_bounds.h"

namespace wedge::meshprep {

namespace {

// "ground", or "ground#N" when the scene has a mesh of that name already.
std::string ground_name(const ImportedScene& scene) {
  auto taken = [&](const std::string& name) {
    return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                       [&](const ImportedMesh& mesh) { return mesh.name == name; });
  };
  std::string name = "ground";
  for (int n = 1; taken(name); ++n) name = "ground#" + std::to_string(n);
  return name;
}

Aabb scene_bounds(const ShadowAsset& asset) {
  Aabb bounds;
  for (const AssetMesh& mesh : asset.meshes) bounds.add(render_bounds(mesh));
  for (const AssetLight& light : asset.lights) bounds.add(light.position);
  if (bounds.empty()) bounds.add(std::array<double, 3>{0, 0, 0});
  // A scene flat in X or Z still gets a tree with area.
  for (int a = 0; a < 3; ++a) {
    if (bounds.max[a] - bounds.min[a] < 1e-3) {
      bounds.min[a] -= 0.5e-3;
      bounds.max[a] += 0.5e-3;
    }
  }
  return bounds;
}

}  // namespace

AssetLight asset_light(const ImportedLight& light) {
  AssetLight asset;
  asset.name = light.name;
  asset.shape = light.shape;
  asset.position = light.position;
  asset.radius = light.radius;
  asset.range = light.range;
  if (light.shape != AssetLightShape::rect) return asset;
  asset.axis_u = light.axis_u;
  asset.axis_v = light.axis_v;
  asset.half_size = light.half_size;
  if (!light.texture.empty()) {
    // Checked here as the viewer will use it: a PNG that decodes to usable weights.
    load_light_texture(light.texture);
    asset.texture.file_name = light.texture.filename().string();
    asset.texture.png = read_file_bytes(light.texture);
    asset.texture.sha256 = sha256_of_file(light.texture);
  }
  return asset;
}

RuntimeSilhouette::RuntimeSilhouette(const AssetMesh& mesh)
    : mesh_(stored_mesh(mesh)), adjacency_{mesh.edges, mesh.face_edges} {}

Silhouette RuntimeSilhouette::operator()(const std::array<double, 3>& light) const {
  return find_silhouette(mesh_, adjacency_, light);
}

TriangleMesh stored_mesh(const AssetMesh& mesh) {
  TriangleMesh result;
  result.positions.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) result.positions.push_back({p[0], p[1], p[2]});
  result.triangles = mesh.triangles;
  return result;
}

SceneTree scene_tree_of(const ShadowAsset& asset) {
  SceneTree tree(asset.tree.bounds, asset.tree.leaf_size);
  for (const AssetMesh& mesh : asset.meshes) tree.insert(mesh.bounds);
  return tree;
}

AssetLoops loop_table(const AssetMesh& mesh, const AssetLight& light, std::uint32_t light_index,
                      std::uint32_t mesh_index) {
  AssetLoops table;
  table.light = light_index;
  table.mesh = mesh_index;
  table.offsets.push_back(0);
  for (const SilhouetteLoop& loop : RuntimeSilhouette(mesh)(light.position).loops) {
    for (size_t i = 0; i < loop.edges.size(); ++i) {
      const bool reversed = loop.vertices[i] == mesh.edges[loop.edges[i]].v1;
      table.edges.push_back(loop.edges[i] << 1 | (reversed ? 1u : 0u));
    }
    table.offsets.push_back(static_cast<std::uint32_t>(table.edges.size()));
    table.flags.push_back(loop.convex ? 1 : 0);
  }
  table.shadow_bounds = extruded_shadow_bounds(mesh.bounds, light.position, light.effective_range);
  return table;
}

namespace {

// One caster's outcome, filled in parallel and read in mesh order.
struct CasterOutcome {
  AssetMesh mesh;
  CasterReport report;
  std::string error;     ///< why it failed, when it did
  bool skipped = false;  ///< --on-open skip made it a receiver
};

AssetReceiver receiver_of(const ImportedMesh& mesh) {
  AssetReceiver receiver{mesh.name, {}, mesh.mesh.triangles};
  for (const auto& p : mesh.mesh.positions)
    receiver.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
  return receiver;
}

Aabb box_of(const TriangleMesh& mesh) {
  Aabb box;
  for (const auto& p : mesh.positions) box.add(p);
  return box;
}

// Every caster is tried, on as many threads as the arena has; each writes only its own
// slot, so the outcome is the same for any thread count. What the cache could not do goes
// to `cache_warnings`.
std::vector<CasterOutcome> prepare_casters(const std::vector<ImportedMesh>& meshes,
                                           const CasterOptions& options, const std::string& source,
                                           const BuildOptions& build,
                                           const std::vector<ImportedLight>& lights,
                                           std::vector<std::string>& cache_warnings) {
  const ShadowLod& lod = build.shadow_lod;
  std::optional<CasterCache> cache;
  // The cache is an optimisation: where it cannot be used, the build goes on without it
  // and says so once.
  std::mutex cache_mutex;
  bool store_failed = false;
  const auto cache_warning = [&](const std::string& warning) {
    std::lock_guard<std::mutex> lock(cache_mutex);
    cache_warnings.push_back(warning);
  };
  if (!build.cache.empty()) {
    try {
      cache.emplace(build.cache);
    } catch (const OutputError& error) {
      cache_warning(std::string(error.what()) + "; building without the cache");
    }
  }
  std::vector<CasterOutcome> outcomes(meshes.size());
  std::vector<Aabb> boxes;
  for (const ImportedMesh& mesh : meshes) boxes.push_back(box_of(mesh.mesh));
  // Weighted by triangles: a scene of one large mesh and many small ones moves evenly.
  size_t triangles = 0;
  for (const ImportedMesh& mesh : meshes)
    triangles += mesh.casts_shadows ? mesh.mesh.triangles.size() : 0;
  Progress progress("meshprep " + source + ": casters", triangles);
  tbb::parallel_for(size_t{0}, meshes.size(), [&](size_t i) {
    const ImportedMesh& mesh = meshes[i];
    CasterOutcome& outcome = outcomes[i];
    if (mesh.casts_shadows) {
      try {
        std::optional<LodTolerance> tolerance;
        if (lod.mode != ShadowLod::Mode::off)
          tolerance = caster_lod_tolerance(lod, boxes, i, lights);
        const LodTolerance* field = tolerance ? &*tolerance : nullptr;
        const std::string key =
            cache ? CasterCache::key(mesh.name, mesh.mesh, options, field) : std::string();
        CacheLookup cached =
            cache ? cache->load(key, options.source, options.shadow_mesh) : CacheLookup{};
        if (!cached.problem.empty()) cache_warning("cache entry " + cached.problem);
        if (cached.caster) {
          outcome.mesh = std::move(cached.caster->mesh);
          outcome.report = std::move(cached.caster->report);
        } else {
          outcome.mesh = prepare_caster(mesh.name, mesh.mesh, options, outcome.report, field);
          const std::string problem =
              cache ? cache->store(key, {outcome.mesh, outcome.report}, options.source) : "";
          std::lock_guard<std::mutex> lock(cache_mutex);
          if (!problem.empty() && !std::exchange(store_failed, true))
            cache_warnings.push_back(problem + "; the cache " + build.cache.string() +
                                     " takes no new entries in this build");
        }
      } catch (const UnclosableMeshError& error) {
        outcome.error = error.what();
        outcome.skipped = options.on_open == OnOpen::skip;
      } catch (const InputError& error) {
        outcome.error = error.what();
      }
    }
    if (mesh.casts_shadows) progress.advance(mesh.mesh.triangles.size());
  });
  return outcomes;
}

}  // namespace

LodTolerance caster_lod_tolerance(const ShadowLod& lod, const std::vector<Aabb>& boxes,
                                  size_t index, const std::vector<ImportedLight>& lights) {
  std::vector<LodLight> lod_lights;
  for (const ImportedLight& light : lights) {
    const double radius = light.shape == AssetLightShape::rect
                              ? std::min(light.half_size[0], light.half_size[1])
                              : light.radius;
    lod_lights.push_back({light.position, radius});
  }
  if (lod.mode == ShadowLod::Mode::fixed) return LodTolerance::uniform(lod.metres, lod_lights);
  std::vector<Aabb> receivers;
  for (size_t m = 0; m < boxes.size(); ++m)
    if (m != index) receivers.push_back(boxes[m]);
  return LodTolerance::from_lights(std::move(lod_lights),
                                   boxes_that_can_be_nearest(boxes[index], receivers),
                                   lod.visibility_error);
}

ShadowAsset build_scene(const std::filesystem::path& input, const BuildOptions& options,
                        SceneReport& report) {
  report.source = input.filename().string();
  ImportedScene scene;
  {
    StageTimer timer(report.times.import, "meshprep " + report.source + ": import");
    scene = import_scene(input, options.import);
  }
  report.warnings = scene.warnings;
  // An asset needs something to draw: an empty scene graph (no meshes, only points or
  // lines) would be written, then refused by check and the viewer. Refuse it here, once.
  if (std::none_of(scene.meshes.begin(), scene.meshes.end(),
                   [](const ImportedMesh& mesh) { return !mesh.mesh.triangles.empty(); }))
    throw InputError(input.string() +
                     ": no triangles to cast or receive shadows (meshes of points or lines, "
                     "and nodes without meshes, are skipped), so there is no asset to build");
  CasterOptions caster_options = options.casters;
  caster_options.source = input.string();
  std::vector<ImportedLight> lights = scene.lights;
  lights.insert(lights.end(), options.lights.begin(), options.lights.end());
  if (options.ground)
    scene.meshes.push_back(ground_plane(scene.meshes, lights, ground_name(scene)));
  std::vector<std::string> cache_warnings;
  std::vector<CasterOutcome> outcomes =
      prepare_casters(scene.meshes, caster_options, report.source, options, lights, cache_warnings);
  std::sort(cache_warnings.begin(), cache_warnings.end());  // threads finish in any order
  report.warnings.insert(report.warnings.end(), cache_warnings.begin(), cache_warnings.end());

  ShadowAsset asset;
  std::vector<std::string> failures;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    CasterOutcome& outcome = outcomes[i];
    if (!scene.meshes[i].casts_shadows || outcome.skipped) {
      report.skipped.push_back(scene.meshes[i].name);
      asset.receivers.push_back(receiver_of(scene.meshes[i]));
      if (outcome.skipped) {
        report.skipped_unclosable.push_back(scene.meshes[i].name);
        report.warnings.push_back(outcome.error + "; kept as a receiver (--on-open skip)");
      }
      continue;
    }
    if (!outcome.error.empty()) {
      failures.push_back(outcome.error);
      continue;
    }
    asset.meshes.push_back(std::move(outcome.mesh));
    report.times.add(outcome.report.times);
    report.warnings.insert(report.warnings.end(), outcome.report.warnings.begin(),
                           outcome.report.warnings.end());
    report.casters.push_back(std::move(outcome.report));
  }
  if (!failures.empty()) {
    std::string message = input.string() + ": " + std::to_string(failures.size()) + " of " +
                          std::to_string(outcomes.size()) + " meshes failed";
    for (const std::string& failure : failures) message += "\n  " + failure;
    message +=
        "\n  (--on-open skip keeps unclosable meshes as receivers, --on-open open writes them "
        "marked open, --on-open slab casts them two-sided as thin slabs)";
    throw InputError(message);
  }

  for (const ImportedLight& light : lights) {
    asset.lights.push_back(asset_light(light));
    report.lights.push_back(light.name);
    report.light_details.push_back(light);
  }
  if (lights.empty())
    report.warnings.push_back(input.string() +
                              ": the scene has no lights, so no loop tables were written "
                              "(add KHR_lights_punctual point lights or --light x,y,z,radius)");
  std::optional<StageTimer> tree_timer(std::in_place, report.times.tree);
  const Aabb bounds = scene_bounds(asset);
  for (AssetLight& light : asset.lights)
    light.effective_range = effective_range(bounds, light.position, light.range);

  SceneTree tree(bounds, options.leaf_size);
  for (AssetMesh& mesh : asset.meshes) mesh.tree_node = tree.node_of(tree.insert(mesh.bounds));
  asset.tree = {bounds, options.leaf_size, tree.depth()};
  report.tree_depth = tree.depth();
  tree_timer.reset();
  StageTimer loops_timer(report.times.loops, "meshprep " + report.source + ": loops");
  for (std::string& warning : light_placement_warnings(asset, input.string()))
    report.warnings.push_back(std::move(warning));

  for (std::uint32_t l = 0; l < asset.lights.size(); ++l) {
    const AssetLight& light = asset.lights[l];
    for (SceneTree::Handle m :
         casters_in_range(tree, culling_light(light, light.effective_range))) {
      if (!asset.meshes[m].closed) continue;  // open meshes have no well-defined silhouette
      asset.loops.push_back(loop_table(asset.meshes[m], light, l, m));
      const AssetLoops& table = asset.loops.back();
      report.loop_tables.push_back(
          {light.name, asset.meshes[m].name, table.flags.size(),
           static_cast<size_t>(std::count(table.flags.begin(), table.flags.end(), 1)),
           table.edges.size()});
    }
  }
  return asset;
}

}  // namespace wedge::meshprep
