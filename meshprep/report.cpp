#include "meshprep/report.h"

#include <sys/resource.h>

#include <algorithm>
#include <map>

#include "core/geometry.h"

namespace wedge::meshprep {

namespace {

nlohmann::json repairs_json(const RepairReport& r) {
  return {{"pointsMerged", r.points_merged},
          {"polygonsRemoved", r.polygons_removed},
          {"polygonsReoriented", r.polygons_reoriented},
          {"pointsSplit", r.points_split},
          {"borderEdgesStitched", r.border_edges_stitched},
          {"nonManifoldVerticesSplit", r.non_manifold_vertices_split},
          {"degenerateFacesRemoved", r.degenerate_faces_removed},
          {"holesFilled", r.holes_filled},
          {"holesFanned", r.holes_fanned},
          {"holeAreaAdded", r.hole_area_added},
          {"holeTrianglesAdded", r.hole_triangles_added},
          {"holesUnfilled", r.holes_unfilled},
          {"facesFlippedOutward", r.faces_flipped_outward}};
}

size_t input_triangles(const SceneReport& report) {
  size_t total = 0;
  for (const CasterReport& c : report.casters) total += c.triangles_in;
  return total;
}

std::map<std::string, const LoopTableReport*> tables_of(const SceneReport& report,
                                                        const std::string& mesh) {
  std::map<std::string, const LoopTableReport*> tables;
  for (const LoopTableReport& t : report.loop_tables)
    if (t.mesh == mesh) tables[t.light] = &t;
  return tables;
}

// Below this many input triangles the process's own memory (its libraries, about 20 MiB)
// outweighs the build's, so peak memory per triangle would say nothing about the build.
constexpr size_t kPeakMemoryPerTriangleFrom = 100000;

double per_triangle(size_t bytes, size_t triangles) {
  return triangles == 0 ? 0.0 : double(bytes) / double(triangles);
}

}  // namespace

size_t peak_memory_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_maxrss) * 1024;
}

nlohmann::json scene_report_json(const SceneReport& report, const BuildFigures& figures) {
  nlohmann::json meshes = nlohmann::json::array();
  for (const CasterReport& c : report.casters) {
    nlohmann::json loops = nlohmann::json::object();
    for (const auto& [light, table] : tables_of(report, c.name))
      loops[light] = {
          {"loops", table->loops}, {"convexLoops", table->convex_loops}, {"edges", table->edges}};
    meshes.push_back({{"name", c.name},
                      {"trianglesIn", c.triangles_in},
                      {"repairs", repairs_json(c.repairs)},
                      {"closed", c.check.closed},
                      {"boundsVolume", c.check.bounds_volume},
                      {"components", c.check.components},
                      {"nestingTested", c.check.nesting_tested},
                      {"volume", c.check.volume},
                      {"area", c.check.area},
                      {"cappedShare", c.capped_share},
                      {"shadowTriangles", c.shadow_triangles},
                      {"shadowVertices", c.shadow_vertices},
                      {"edges", c.edges},
                      {"shadowLod",
                       {{"proxyTriangles", c.proxy_triangles},
                        {"tolerance", {{"min", c.lod_min_tolerance}, {"max", c.lod_max_tolerance}}},
                        {"selfShadowedVertices", c.lod_self_shadowed},
                        {"rounds", c.lod_rounds}}},
                      {"enclosedShellsDropped",
                       {{"shells", c.enclosed_shells}, {"triangles", c.enclosed_triangles}}},
                      {"cached", c.cached},
                      {"loopsPerLight", loops}});
  }
  nlohmann::json lights = nlohmann::json::array();
  for (const ImportedLight& light : report.light_details) {
    nlohmann::json entry = {{"name", light.name},
                            {"shape", light_shape_name(light.shape)},
                            {"position", light.position},
                            {"radius", light.radius},
                            {"radiusSource", light.radius_source},
                            {"range", light.range}};
    if (light.shape == AssetLightShape::rect) {
      entry["u"] = light.axis_u;
      entry["v"] = light.axis_v;
      entry["halfSize"] = light.half_size;
      if (!light.texture.empty()) entry["texture"] = light.texture.filename().string();
    }
    lights.push_back(std::move(entry));
  }
  const StageTimes& t = report.times;
  const nlohmann::json stages = {{"import", t.import},
                                 {"repair", t.repair},
                                 {"closure", t.closure},
                                 {"shadowLod", t.shadow_lod},
                                 {"shadowLodRays", t.lod_rays},
                                 {"shadowLodCollapses", t.lod_collapses},
                                 {"shadowLodChecks", t.lod_checks},
                                 {"adjacency", t.adjacency},
                                 {"shadowMesh", t.shadow_mesh},
                                 {"loops", t.loops},
                                 {"tree", t.tree},
                                 {"encode", t.encode},
                                 {"write", t.write}};
  const size_t triangles = input_triangles(report);
  return {{"source", report.source},
          {"meshes", meshes},
          {"skippedNoShadows", report.skipped},
          {"skippedUnclosable", report.skipped_unclosable},
          {"lights", report.lights},
          {"lightDetails", lights},
          {"treeDepth", report.tree_depth},
          {"warnings", report.warnings},
          {"stageSeconds", stages},
          {"assetBytes", figures.asset_bytes},
          {"assetBytesPerTriangle", per_triangle(figures.asset_bytes, triangles)},
          {"peakMemoryBytes", figures.peak_memory_bytes},
          {"peakMemoryBytesPerTriangle", per_triangle(figures.peak_memory_bytes, triangles)}};
}

void print_scene_summary(std::FILE* out, const SceneReport& report, const BuildFigures& figures,
                         bool verbose) {
  std::fprintf(out, "%s: %zu casters, %zu lights, scene tree depth %u, asset %zu bytes\n",
               report.source.c_str(), report.casters.size(), report.lights.size(),
               report.tree_depth, figures.asset_bytes);
  for (const CasterReport& c : report.casters) {
    const RepairReport& r = c.repairs;
    const size_t repairs = r.total();
    std::fprintf(out, "  %-24s %8zu triangles in, %6zu repairs, %8zu shadow triangles, %8zu edges",
                 c.name.c_str(), c.triangles_in, repairs, c.shadow_triangles, c.edges);
    for (const auto& [light, table] : tables_of(report, c.name))
      std::fprintf(out, ", %zu loops for %s", table->loops, light.c_str());
    std::fprintf(out, "\n");
    if (c.proxy_triangles > 0) {
      std::fprintf(out, "    shadow proxy: %zu of %zu triangles, tolerance %.3g to %.3g m",
                   c.proxy_triangles, c.triangles_in, c.lod_min_tolerance, c.lod_max_tolerance);
      if (c.lod_self_shadowed > 0)
        std::fprintf(out, " (%zu vertices bounded by its shadow on itself)", c.lod_self_shadowed);
      if (c.lod_rounds > 1) std::fprintf(out, ", %zu simplifications", c.lod_rounds);
      std::fprintf(out, "\n");
    }
    if (c.enclosed_shells > 0)
      std::fprintf(out,
                   "    dropped %zu shells sealed inside it (%zu triangles): they cast nothing\n",
                   c.enclosed_shells, c.enclosed_triangles);
    if (r.holes_filled + r.holes_fanned > 0)
      std::fprintf(
          out, "    filled %zu holes with %zu triangles%s\n", r.holes_filled + r.holes_fanned,
          r.hole_triangles_added,
          r.holes_fanned > 0
              ? (" (" + std::to_string(r.holes_fanned) + " long ones by a centroid fan)").c_str()
              : "");
    if (!verbose) continue;
    if (r.changed()) std::fprintf(out, "    repairs: %s\n", r.describe().c_str());
    for (const auto& [light, table] : tables_of(report, c.name)) {
      std::fprintf(out, "    light %s: %zu loops (%zu convex), %zu silhouette edges\n",
                   light.c_str(), table->loops, table->convex_loops, table->edges);
    }
  }
  const size_t cached =
      static_cast<size_t>(std::count_if(report.casters.begin(), report.casters.end(),
                                        [](const CasterReport& c) { return c.cached; }));
  if (cached > 0)
    std::fprintf(out, "  %zu of %zu casters read from the cache\n", cached, report.casters.size());
  for (const std::string& name : report.skipped)
    std::fprintf(
        out, "  %-24s %s: receiver only, no shadow mesh\n", name.c_str(),
        std::count(report.skipped_unclosable.begin(), report.skipped_unclosable.end(), name)
            ? "cannot be closed"
            : "castShadows false");
  for (const std::string& warning : report.warnings)
    std::fprintf(out, "  warning: %s\n", warning.c_str());
  if (verbose) {
    const StageTimes& t = report.times;
    std::fprintf(
        out,
        "  stages (s): import %.3f, repair %.3f, closure %.3f, shadow lod %.3f, adjacency %.3f, "
        "shadow mesh %.3f, loops %.3f, tree %.3f, encode %.3f, write %.3f\n",
        t.import, t.repair, t.closure, t.shadow_lod, t.adjacency, t.shadow_mesh, t.loops, t.tree,
        t.encode, t.write);
    if (t.shadow_lod > 0)
      std::fprintf(out, "  shadow lod (s): self-shadow rays %.3f, collapses %.3f, checks %.3f\n",
                   t.lod_rays, t.lod_collapses, t.lod_checks);
  }
  const size_t triangles = input_triangles(report);
  if (triangles >= kPeakMemoryPerTriangleFrom) {
    std::fprintf(out, "  %.1f asset bytes and %.0f bytes of peak memory per input triangle\n",
                 per_triangle(figures.asset_bytes, triangles),
                 per_triangle(figures.peak_memory_bytes, triangles));
  } else {
    std::fprintf(out, "  %.1f asset bytes per input triangle, %.0f MiB of peak memory\n",
                 per_triangle(figures.asset_bytes, triangles),
                 double(figures.peak_memory_bytes) / double(1 << 20));
  }
}

std::array<double, 3> emission_direction(const AssetLight& light) {
  // A rectangle emits towards -(u x v) (formats/shadow_asset.h).
  const glm::dvec3 n = -glm::cross(to_dvec3(light.axis_u), to_dvec3(light.axis_v));
  return {n.x, n.y, n.z};
}

nlohmann::json asset_info_json(const ShadowAsset& asset) {
  nlohmann::json meshes = nlohmann::json::array();
  for (const AssetMesh& m : asset.meshes) {
    meshes.push_back({{"name", m.name},
                      {"closed", m.closed},
                      {"vertices", m.positions.size()},
                      {"triangles", m.triangles.size()},
                      {"edges", m.edges.size()},
                      {"shadowTriangles", m.shadow.indices.size() / 3},
                      {"bounds", {{"min", m.bounds.min}, {"max", m.bounds.max}}},
                      {"treeNode", m.tree_node}});
    if (m.lod)
      meshes.back()["shadowLod"] = {
          {"fullTriangles", m.lod->render_triangles.size()},
          {"proxyTriangles", m.triangles.size()},
          {"tolerance", {{"min", m.lod->min_tolerance}, {"max", m.lod->max_tolerance}}}};
  }
  nlohmann::json receivers = nlohmann::json::array();
  for (const AssetReceiver& r : asset.receivers)
    receivers.push_back(
        {{"name", r.name}, {"vertices", r.positions.size()}, {"triangles", r.triangles.size()}});
  nlohmann::json lights = nlohmann::json::array();
  for (const AssetLight& l : asset.lights) {
    lights.push_back({{"name", l.name},
                      {"shape", light_shape_name(l.shape)},
                      {"position", l.position},
                      {"radius", l.radius},
                      {"range", l.range},
                      {"effectiveRange", l.effective_range}});
    if (l.shape == AssetLightShape::rect) {
      nlohmann::json& rect = lights.back();
      rect["u"] = l.axis_u;
      rect["v"] = l.axis_v;
      rect["halfSize"] = l.half_size;
      rect["emits"] = emission_direction(l);
      if (!l.texture.png.empty())
        rect["texture"] = {{"file", l.texture.file_name},
                           {"sha256", l.texture.sha256},
                           {"bytes", l.texture.png.size()}};
    }
  }
  nlohmann::json loops = nlohmann::json::array();
  for (const AssetLoops& t : asset.loops) {
    loops.push_back({{"light", asset.lights[t.light].name},
                     {"mesh", asset.meshes[t.mesh].name},
                     {"loops", t.flags.size()},
                     {"convexLoops", std::count(t.flags.begin(), t.flags.end(), 1)},
                     {"edges", t.edges.size()}});
  }
  return {{"generator", asset.generator},
          {"formatVersion", asset.version},
          {"meshes", meshes},
          {"receivers", receivers},
          {"lights", lights},
          {"loopTables", loops},
          {"sceneTree",
           {{"depth", asset.tree.depth},
            {"leafSize", asset.tree.leaf_size},
            {"bounds", {{"min", asset.tree.bounds.min}, {"max", asset.tree.bounds.max}}}}}};
}

}  // namespace wedge::meshprep
