#include "viewer/bench/planar.h"

#include <cmath>

#include "core/sha256.h"
#include "lutgen/ama4d.h"
#include "lutgen/asset_planar_light.h"
#include "meshprep/caster.h"
#include "meshprep/scene_build.h"
#include "viewer/bench/bench.h"
#include "viewer/frame/metrics.h"
#include "viewer/methods/method_registry.h"
#include "viewer/render.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

namespace {

// A sphere of the bench panel's bounding radius at its centre.
AssetLight sphere() {
  AssetLight light;
  light.name = "sphere";
  light.position = {0.3, 5, 0.2};
  light.radius = std::hypot(0.6, 0.4);
  return light;
}

RenderOptions view(int width, int height) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.camera.eye = {4, 7, 7};
  options.camera.target = {-0.5, 0, -0.5};
  return options;
}

}  // namespace

ShadowAsset planar_bench_scene(AssetLight light) {
  ShadowAsset asset;
  meshprep::CasterReport report;
  TriangleMesh box;
  for (int corner = 0; corner < 8; ++corner)
    box.positions.push_back(
        {corner & 1 ? 1.0 : -1.0, corner & 2 ? 2.0 : 1.0, corner & 4 ? 1.0 : -1.0});
  // Outward, counter-clockwise seen from outside.
  box.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                   {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  asset.meshes.push_back(meshprep::prepare_caster("box", box, {}, report));
  asset.receivers.push_back(
      {"ground", {{-8, 0, -8}, {8, 0, -8}, {8, 0, 8}, {-8, 0, 8}}, {{0, 2, 1}, {0, 3, 2}}});
  light.effective_range = 40;
  asset.lights.push_back(light);
  asset.loops.push_back(meshprep::loop_table(asset.meshes[0], asset.lights[0], 0, 0));
  asset.tree.bounds = asset.meshes[0].bounds;
  return asset;
}

AssetLight planar_bench_panel(const std::vector<std::uint8_t>& png, const std::string& name) {
  AssetLight light;
  light.name = png.empty() ? "rect" : "softbox";
  light.shape = AssetLightShape::rect;
  light.position = {0.3, 5, 0.2};
  light.axis_u = {1, 0, 0};
  light.axis_v = {0, 0, -1};
  light.half_size = {0.6, 0.4};
  light.radius = std::hypot(0.6, 0.4);
  if (!png.empty()) {
    light.texture.png = png;
    light.texture.file_name = name;
    light.texture.sha256 = sha256_hex(png.data(), png.size());
  }
  return light;
}

PlanarTargets run_planar_bench(int width, int height, int frames,
                               const std::vector<std::uint8_t>& texture_png,
                               const std::string& texture_name, std::vector<BenchRun>& rows) {
  std::vector<AssetLight> lights = {sphere(), planar_bench_panel({}, "")};
  if (!texture_png.empty()) lights.push_back(planar_bench_panel(texture_png, texture_name));
  PlanarTargets targets;
  double sphere_pass = 0, table_pass = 0;
  // The last light's tables, its sector-triangle table first, kept for the paired cost.
  std::vector<std::unique_ptr<CoverageTable>> last_tables;
  for (const AssetLight& light : lights) {
    const ShadowAsset asset = planar_bench_scene(light);
    const GpuScene scene = upload_scene(asset);
    RenderOptions reference = view(width, height);
    reference.method = &first_of(MethodFamily::ray_traced);
    reference.settings.samples = 1024;
    const FloatImage truth = visibility_image(render_frame(asset, scene, reference));
    // The coverages: analytic, and for a rectangle its sector-triangle table and AAM03's.
    std::vector<std::unique_ptr<CoverageTable>> tables;
    if (light.shape == AssetLightShape::rect) {
      const std::unique_ptr<LightShape> shape = planar_light_of(light).shape();
      const int n = light.texture.png.empty() ? 8 : kTexturedLightTableSize;
      for (const Ama4dLayout layout : {Ama4dLayout::sector_triangle, Ama4dLayout::endpoints}) {
        Ama4dTable table = bake_ama4d(*shape, layout == Ama4dLayout::endpoints ? 32 : n,
                                      PixelStorage::half, layout);
        table.texture_file = light.texture.file_name;
        table.texture_sha256 = light.texture.sha256;
        const std::string name = ama4d_layout_name(layout) + "-" + std::to_string(table.n);
        tables.push_back(std::make_unique<CoverageTable>(std::move(table), name));
      }
    }
    std::vector<CoverageMode> coverages = {{}};
    for (const auto& table : tables)
      coverages.push_back(CoverageMode{CoverageMode::Kind::table, {table.get()}});
    for (const CoverageMode& coverage : coverages) {
      RenderOptions options = view(width, height);
      options.method = &bench_target_method();
      options.frames = frames;
      options.settings.coverage = coverage;
      const FrameResult frame = render_frame(asset, scene, options);
      const ErrorMetrics metrics = compare_visibility(frame, truth, asset.lights, "truth");
      BenchRun row = bench_row(options, frame, metrics);
      row.light = row.method + "(" + light.name + ")";
      row.label = row.method + " " + light.name + " " + row.coverage;
      rows.push_back(row);
      targets.rms[light.name][row.coverage] = metrics.rms;
      if (light.shape != AssetLightShape::rect) sphere_pass = row.shadow_pass_ms->median;
      if (light.name == lights.back().name && row.coverage.rfind("sector-triangle", 0) == 0)
        table_pass = row.shadow_pass_ms->median;
    }
    last_tables = std::move(tables);
  }
  // The cost ratio frame by frame in pairs (paired_shadow_pass_ratio).
  const ShadowAsset sphere_asset = planar_bench_scene(lights.front()),
                    planar_asset = planar_bench_scene(lights.back());
  const GpuScene sphere_scene = upload_scene(sphere_asset),
                 planar_scene = upload_scene(planar_asset);
  RenderOptions options = view(width, height);
  options.method = &bench_target_method();
  const std::unique_ptr<ShadowMethod> sphere_method = prepared_method(options, sphere_scene);
  options.settings.coverage = CoverageMode{CoverageMode::Kind::table, {last_tables.front().get()}};
  const std::unique_ptr<ShadowMethod> table_method = prepared_method(options, planar_scene);
  const double paired =
      paired_shadow_pass_ratio({sphere_asset, sphere_scene, *sphere_method},
                               {planar_asset, planar_scene, *table_method}, options, frames);
  // The last light's own "analytic" E (a textured light's exact texel term, a uniform
  // rectangle's closed form) against its sector-triangle table, paired the same way.
  options.settings.coverage = {};
  const std::unique_ptr<ShadowMethod> analytic_method = prepared_method(options, planar_scene);
  const double analytic_over_table =
      paired_shadow_pass_ratio({planar_asset, planar_scene, *table_method},
                               {planar_asset, planar_scene, *analytic_method}, options, frames);
  targets.table_pass = {lights.back().name, table_pass, sphere_pass, paired,
                        table_pass / sphere_pass};
  targets.analytic_pass = {
      lights.back().name,
      planar_scene.light_tables[0] ? planar_scene.light_tables[0]->name() : "analytic",
      analytic_over_table};
  return targets;
}

}  // namespace wedge::viewer
