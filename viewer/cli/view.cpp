// `wedgeview SCENE.glb`: renders a shadow asset in a window, or headless (EGL, Mesa
// llvmpipe) with a shadow method or the ray-traced reference, and writes a screenshot,
// the dumps of docs/dumps.md section 8, error metrics against a reference dump, and a
// JSON report.
#include <cstdio>
#include <optional>

#include "core/cli_main.h"
#include "core/file_io.h"
#include "core/json_report.h"
#include "formats/image_files.h"
#include "formats/light_texture.h"
#include "viewer/cli/commands.h"
#include "viewer/frame/difference_chart.h"
#include "viewer/frame/frame_files.h"
#include "viewer/frame/metrics.h"
#include "viewer/gl/context.h"
#include "viewer/interactive.h"
#include "viewer/methods/method_registry.h"
#include "viewer/scene/table_manifest.h"

namespace wedge::viewer::cli {

namespace {

struct ViewCommand {
  std::filesystem::path scene, screenshot, visibility, position, json, compare_to, difference;
  std::string size = "320x240";
  std::string camera;  ///< --camera ex,ey,ez,tx,ty,tz; empty: the default view
  double fov = 0;      ///< --fov degrees; 0: the default
  bool headless = false;
  int window_frames = 0;
  std::string coverage;  ///< empty: the --tables manifest where there is one, else analytic
  std::string fused_pattern = "rotated";
  std::string trace = "render";        ///< --trace: what the reference's rays meet
  std::string method{kDefaultMethod};  ///< --method as given; run() looks it up into render
  std::filesystem::path tables;
  RenderOptions render;
};

// A --coverage table: the path as given, or else its name in the --tables folder.
std::filesystem::path table_file(const std::filesystem::path& name,
                                 const std::filesystem::path& tables) {
  if (tables.empty() || std::filesystem::exists(name) || name.has_parent_path()) return name;
  return tables / name;
}

// The frame's dumps and screenshot, each where asked for.
void write_frame_files(const ViewCommand& command, const FrameResult& frame,
                       const ShadowAsset& asset) {
  const std::string scene_name = command.scene.filename().string();
  const std::string method_name(command.render.method->name);
  if (!command.visibility.empty())
    write_visibility_dump(command.visibility, frame, asset, method_name, scene_name);
  if (!command.position.empty())
    write_position_dump(command.position, frame, asset, method_name, scene_name);
  if (!command.screenshot.empty()) write_screenshot(command.screenshot, frame, asset);
}

nlohmann::json spread_json(const Spread& spread) {
  return {{"median", spread.median}, {"min", spread.min}, {"max", spread.max}};
}

// The run's JSON report: what was rendered, how, at what cost, and what culling did.
nlohmann::json frame_report(const ViewCommand& command, const FrameResult& frame,
                            const ShadowAsset& asset, const HeadlessContext& context) {
  const MethodEntry& method = *command.render.method;
  const Camera& camera = command.render.camera;
  nlohmann::json report = {{"scene", command.scene.filename().string()},
                           {"method", std::string(method.name)},
                           {"renderer", context.renderer()},
                           {"eglPlatform", context.platform()},
                           {"width", frame.width},
                           {"height", frame.height},
                           {"lights", asset.lights.size()},
                           {"frames", frame.frame_milliseconds.size()},
                           {"frameMilliseconds", spread_json(spread_of(frame.frame_milliseconds))},
                           {"drawCalls", frame.counters.draw_calls},
                           {"wedges", frame.counters.wedges},
                           {"shadowVolumeTriangles", frame.counters.shadow_volume_triangles},
                           {"camera",
                            {{"eye", {camera.eye.x, camera.eye.y, camera.eye.z}},
                             {"target", {camera.target.x, camera.target.y, camera.target.z}},
                             {"fovDegrees", camera.fov_y_degrees}}},
                           {"culling",
                            {{"enabled", command.render.culling},
                             {"lightsCulled", frame.counters.lights_culled},
                             {"castersOutOfRange", frame.counters.casters_out_of_range},
                             {"volumesOutsideView", frame.counters.volumes_outside_view}}}};
  if (method.family != MethodFamily::ray_traced)
    report["shadowPassMilliseconds"] = spread_json(spread_of(frame.shadow_milliseconds));
  else {
    report["samples"] = command.render.settings.samples;
    report["trace"] = command.trace;
  }
  if (method.takes_coverage) {
    report["coverage"] = command.render.settings.coverage.name();
    report["horizon"] = command.render.settings.horizon;
  }
  if (method.samples_the_light) {
    report["fusedSamples"] = command.render.settings.fused.samples;
    report["fusedPattern"] = command.render.settings.fused.rotated ? "rotated" : "fixed";
  }
  return report;
}

// --compare-to: the error metrics against a reference dump, printed and returned for the
// report, and the --difference image.
nlohmann::json compare_report(const ViewCommand& command, const FrameResult& frame,
                              const ShadowAsset& asset) {
  const FloatImage reference = read_float_exr(command.compare_to);
  const ErrorMetrics metrics =
      compare_visibility(frame, reference, asset.lights, command.compare_to.string());
  std::printf("  against %s: RMS %.4f, max %.4f, %.2f%% of pixels off by more than 0.05\n",
              command.compare_to.string().c_str(), metrics.rms, metrics.max,
              100 * metrics.share_over_0_05);
  nlohmann::json report = {{"reference", command.compare_to.string()},
                           {"rms", metrics.rms},
                           {"max", metrics.max},
                           {"shareOver0.05", metrics.share_over_0_05},
                           {"pixels", metrics.pixels},
                           {"worst",
                            {{"pixel", {metrics.worst.x, metrics.worst.y}},
                             {"light", metrics.worst.light},
                             {"position", metrics.worst.position},
                             {"value", metrics.worst.value},
                             {"reference", metrics.worst.reference}}}};
  if (!command.difference.empty())
    report["differenceScale"] =
        write_difference_chart(command.difference, frame, reference, asset.lights);
  return report;
}

// --coverage: analytic, solid, or a table file; without it, the tables of the --tables
// folder's manifest where it has one, else analytic. The tables are kept alive in `owned`.
CoverageMode coverage_for(const ViewCommand& command, const ShadowAsset& asset,
                          std::vector<std::unique_ptr<CoverageTable>>& owned) {
  const bool from_manifest = command.coverage.empty() && !command.tables.empty();
  if (from_manifest && has_table_manifest(command.tables)) {
    owned = read_table_manifest(command.tables, asset);
  } else if (from_manifest) {
    // A folder without a manifest serves only tables --coverage names: say so, or the run
    // looks as though it used them.
    if (!cli_settings().quiet)
      std::fprintf(stderr,
                   "wedgeview: warning: --tables %s has no tables.json (lutgen fit --for writes "
                   "one) and --coverage names no table in it, so E is analytic\n",
                   command.tables.string().c_str());
    return {};
  } else if (command.coverage.empty() || command.coverage == "analytic") {
    return {};
  } else if (command.coverage == "solid") {
    return {CoverageMode::Kind::solid_angle, {}};
  } else {
    owned.push_back(std::make_unique<CoverageTable>(table_file(command.coverage, command.tables)));
  }
  CoverageMode mode{CoverageMode::Kind::table, {}};
  for (const auto& table : owned) mode.tables.push_back(table.get());
  return mode;
}

void run(ViewCommand& command) {
  parse_size(command.size, command.render);
  command.render.method = &find_method(command.method);
  command.render.settings.fused.rotated = command.fused_pattern == "rotated";
  command.render.settings.traced_casters =
      command.trace == "shadow" ? TracedCasters::shadow : TracedCasters::render;
  if (!command.difference.empty() && command.compare_to.empty())
    throw UsageError("--difference needs --compare-to (the image it differs from)");
  const ShadowAsset asset = read_shadow_asset(command.scene);
  // A visibility dump holds one channel per light (docs/dumps.md): with no light there is
  // nothing to write or to compare.
  if (asset.lights.empty() && (!command.visibility.empty() || !command.compare_to.empty()))
    throw InputError(command.scene.string() + ": the scene has no lights, so it has no " +
                     "visibility to " + (command.visibility.empty() ? "compare" : "dump"));
  command.render.camera = camera_for(drawn_bounds(asset), command.camera, command.fov);
  if (!command.headless) {
    InteractiveOptions interactive{command.render, command.window_frames, command.screenshot};
    run_interactive(asset, interactive);
    return;
  }
  HeadlessContext context;
  std::vector<std::unique_ptr<CoverageTable>> tables;
  command.render.settings.coverage = coverage_for(command, asset, tables);
  for (const auto& table : tables) require_table_serves_a_light(*table, asset);
  const GpuScene scene = upload_scene(asset);
  const FrameResult frame = render_frame(asset, scene, command.render);
  write_frame_files(command, frame, asset);
  nlohmann::json report = frame_report(command, frame, asset, context);
  std::printf("%s: %s, %d x %d, %zu lights, frame %.2f ms (median of %zu), %zu draw calls\n",
              command.scene.filename().string().c_str(),
              std::string(command.render.method->name).c_str(), frame.width, frame.height,
              asset.lights.size(), spread_of(frame.frame_milliseconds).median,
              frame.frame_milliseconds.size(), frame.counters.draw_calls);
  if (!command.compare_to.empty()) report["compare"] = compare_report(command, frame, asset);
  write_json_report(command.json, report);
}

}  // namespace

int view_main(int argc, char** argv) {
  CLI::App app{"wedgeview: real-time penumbra-wedge shadows from baked assets"};
  app.footer(
      "Commands:\n"
      "  wedgeview SCENE.glb [options]            render a window, or --headless off-screen\n"
      "  wedgeview bench SCENE.glb -o DIR [...]   every method against the Embree reference:\n"
      "                                           speed-against-accuracy and growth charts\n"
      "                                           (wedgeview bench --help for its options)");
  add_common_flags(app, "wedgeview", WEDGE_VERSION);
  ViewCommand command;
  app.add_option("scene", command.scene, "a meshprep shadow asset (.glb)")
      ->required()
      ->check(input_file());
  app.add_flag("--headless", command.headless,
               "render off-screen through EGL (no display); else open a window");
  app.add_option("--window-frames", command.window_frames,
                 "window: quit after this many frames (0: on Escape)")
      ->capture_default_str();
  std::string methods_help;
  for (const MethodEntry& entry : shadow_methods())
    methods_help += "\n  " + std::string(entry.name) + ": " + std::string(entry.summary);
  app.add_option("--method", command.method,
                 method_name_list() + "; " + std::string(kDefaultMethodReason) + ":" + methods_help)
      ->capture_default_str()
      ->check(
          [](const std::string& name) {
            try {
              find_method(name);
              return std::string();
            } catch (const UsageError& error) {
              return std::string(error.what());
            }
          },
          "METHOD");
  app.add_option("--samples", command.render.settings.samples,
                 "ray-traced rays per pixel and light")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  app.add_option("--trace", command.trace,
                 "reference: the casters' meshes its rays meet, render (the truth) or shadow "
                 "(the shadow proxies of meshprep --shadow-lod, as the wedge methods extrude "
                 "them: against the truth, a proxy's own error apart from any method's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"render", "shadow"}));
  app.add_option("--fused-samples", command.render.settings.fused.samples,
                 "wedge-fused: light samples per pixel where layers overlap (docs/scenes.md "
                 "section 10)")
      ->capture_default_str()
      ->check(CLI::IsMember({8, 16, 32, 64, 128}));
  app.add_option("--fused-pattern", command.fused_pattern,
                 "wedge-fused: the samples fixed, or turned per pixel (rotated)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fixed", "rotated"}));
  app.add_option("--size", command.size, "frame size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--camera", command.camera,
                 "eye and target in metres, ex,ey,ez,tx,ty,tz (default: the whole scene from "
                 "above and to the side)");
  app.add_option("--fov", command.fov, "vertical field of view in degrees (default 50)")
      ->check(finite_within(1.0, 170.0));
  app.add_option("--frames", command.render.frames, "frames timed")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option(
      "--coverage", command.coverage,
      "wedge E: analytic (disk, docs/coverage.md section 1), solid (solid angle), or a sphere3d "
      "or disk ama4d table .exr (a bare name is looked up in --tables); without it, the "
      "tables of the --tables folder's `lutgen fit --for` manifest, each for the lights it "
      "serves, where it has one, else analytic");
  app.add_option("--tables", command.tables,
                 "the folder of lutgen tables for --coverage, or of a `lutgen fit --for` "
                 "manifest (tables.json)")
      ->check(input_folder());
  app.add_flag_callback(
      "--no-culling", [&command] { command.render.culling = false; },
      "draw every shadow volume (no thesis 5.4 culling)");
  app.add_flag_callback(
      "--no-horizon", [&command] { command.render.settings.horizon = false; },
      "methods with --coverage: do not clip the light to the receiver's horizon");
  app.add_option("--screenshot", command.screenshot, "write a shaded PNG")
      ->check(output_file({".png"}, "--screenshot"));
  app.add_option("--dump-visibility", command.visibility, "write VIS.exr (docs/dumps.md section 8)")
      ->check(output_file({".exr"}, "--dump-visibility"));
  app.add_option("--dump-position", command.position, "write POS.exr (docs/dumps.md section 8)")
      ->check(output_file({".exr"}, "--dump-position"));
  app.add_option("--compare-to", command.compare_to, "a VIS.exr to measure the error against")
      ->check(input_file());
  app.add_option("--difference", command.difference,
                 "with --compare-to: write a false-colour difference PNG")
      ->check(output_file({".png"}, "--difference"));
  app.add_option("--json", command.json, "write the report as JSON")
      ->check(output_file({".json"}, "--json"));
  app.callback([&command] { run(command); });
  return run_cli(app, argc, argv, "wedgeview");
}

}  // namespace wedge::viewer::cli
