// wedgeview: renders a shadow asset headless (EGL, Mesa llvmpipe) with a shadow method or
// the ray-traced reference, and writes a screenshot, the dumps of docs/dumps.md section
// 8, error metrics against a reference dump, and a JSON report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "core/cli_main.h"
#include "core/file_io.h"
#include "core/json_report.h"
#include "formats/image_files.h"
#include "formats/light_texture.h"
#include "viewer/bench.h"
#include "viewer/difference_chart.h"
#include "viewer/frame_files.h"
#include "viewer/gl/context.h"
#include "viewer/interactive.h"
#include "viewer/method_registry.h"
#include "viewer/metrics.h"
#include "viewer/table_manifest.h"

namespace {

using namespace wedge;
using namespace wedge::viewer;

struct ViewCommand {
  std::filesystem::path scene, screenshot, visibility, position, json, compare_to, difference;
  std::string size = "320x240";
  std::string camera;  ///< --camera ex,ey,ez,tx,ty,tz; empty: the default view
  double fov = 0;      ///< --fov degrees; 0: the default
  bool headless = false;
  int window_frames = 0;
  std::string coverage;  ///< empty: the --tables manifest where there is one, else analytic
  std::string fused_pattern = "rotated";
  std::string trace = "render";  ///< --trace: what the reference's rays meet
  std::filesystem::path tables;
  RenderOptions render;
};

void parse_size(const std::string& text, RenderOptions& render) {
  int width = 0, height = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> width >> x >> height) || x != 'x' || width <= 0 || height <= 0 || width > 8192 ||
      height > 8192)
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT, each 1 to 8192");
  render.width = width;
  render.height = height;
}

// The camera of a run: the default view of the scene's bounds, then --camera
// "ex,ey,ez,tx,ty,tz" (eye and target, metres) and --fov (vertical degrees) over it.
Camera camera_for(const Aabb& bounds, const std::string& eye_target, double fov) {
  Camera camera = default_camera(bounds);
  if (!eye_target.empty()) {
    const std::vector<double> values = comma_separated_numbers(eye_target, "--camera");
    if (values.size() != 6)
      throw UsageError("--camera " + eye_target + ": expected ex,ey,ez,tx,ty,tz (eye, target)");
    camera.eye = {values[0], values[1], values[2]};
    camera.target = {values[3], values[4], values[5]};
    if (camera.eye == camera.target)
      throw UsageError("--camera " + eye_target + ": the eye and the target coincide");
  }
  if (fov != 0) camera.fov_y_degrees = fov;
  return camera;
}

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
  if (!command.visibility.empty())
    write_visibility_dump(command.visibility, frame, asset, command.render.method, scene_name);
  if (!command.position.empty())
    write_position_dump(command.position, frame, asset, command.render.method, scene_name);
  if (!command.screenshot.empty()) write_screenshot(command.screenshot, frame, asset);
}

nlohmann::json spread_json(const Spread& spread) {
  return {{"median", spread.median}, {"min", spread.min}, {"max", spread.max}};
}

// The run's JSON report: what was rendered, how, at what cost, and what culling did.
nlohmann::json frame_report(const ViewCommand& command, const FrameResult& frame,
                            const ShadowAsset& asset, const HeadlessContext& context) {
  const MethodEntry& method = find_method(command.render.method);
  const Camera& camera = command.render.camera;
  nlohmann::json report = {{"scene", command.scene.filename().string()},
                           {"method", command.render.method},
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
  if (method_kind(method) == "gpu")
    report["shadowPassMilliseconds"] = spread_json(spread_of(frame.shadow_milliseconds));
  else {
    report["samples"] = command.render.samples;
    report["trace"] = command.trace;
  }
  if (method.takes_coverage) {
    report["coverage"] = command.render.coverage.name();
    report["horizon"] = command.render.horizon;
  }
  if (method.name == "wedge-fused") {
    report["fusedSamples"] = command.render.fused.samples;
    report["fusedPattern"] = command.render.fused.rotated ? "rotated" : "fixed";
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
  command.render.fused.rotated = command.fused_pattern == "rotated";
  command.render.traced_casters =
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
  command.render.coverage = coverage_for(command, asset, tables);
  for (const auto& table : tables) require_table_serves_a_light(*table, asset);
  const GpuScene scene = upload_scene(asset);
  const FrameResult frame = render_frame(asset, scene, command.render);
  write_frame_files(command, frame, asset);
  nlohmann::json report = frame_report(command, frame, asset, context);
  std::printf("%s: %s, %d x %d, %zu lights, frame %.2f ms (median of %zu), %zu draw calls\n",
              command.scene.filename().string().c_str(), command.render.method.c_str(), frame.width,
              frame.height, asset.lights.size(), spread_of(frame.frame_milliseconds).median,
              frame.frame_milliseconds.size(), frame.counters.draw_calls);
  if (!command.compare_to.empty()) report["compare"] = compare_report(command, frame, asset);
  write_json_report(command.json, report);
}

// LOD off against auto on the whole growth scene, for `method`: its rows of both at the
// largest caster count.
nlohmann::json lod_summary(const nlohmann::json& growth, std::string_view method) {
  nlohmann::json off, on;
  for (const auto& row : growth) {
    const std::string name = row["method"].get<std::string>();
    if (name == method) off = row;
    if (name == lod_series(method)) on = row;
  }
  return {{"method", method},
          {"off", off},
          {"auto", on},
          {"wedgesOffOverAuto",
           off["wedges"].get<double>() / std::max(1.0, on["wedges"].get<double>())},
          {"shadowPassOffOverAuto", off["shadowPassMilliseconds"].get<double>() /
                                        on["shadowPassMilliseconds"].get<double>()}};
}

// lod_summary for the bench's target method, with `methods` holding every penumbra-wedge
// method's.
nlohmann::json lod_summaries(const nlohmann::json& growth) {
  nlohmann::json summary = lod_summary(growth, bench_target_method().name);
  summary["methods"] = nlohmann::json::array();
  for (const MethodEntry& entry : shadow_methods())
    if (entry.family == MethodFamily::penumbra_wedges)
      summary["methods"].push_back(lod_summary(growth, entry.name));
  return summary;
}

struct BenchCommand {
  std::filesystem::path scene, output = "out/bench", json, tables, growth, growth_lod,
                               planar_texture;
  std::string size = "320x240";
  std::string camera;
  double fov = 0;
  BenchOptions bench;
  bool check_targets = false;
};

// The tables in `folder` that the wedge shaders can use for a light of `asset` (sphere3d
// and disk ama4d tables for sphere lights, ama4d tables of a planar light's shape), in
// name order; the other .exr files are listed in `skipped` with the reason.
std::vector<std::filesystem::path> usable_tables(const std::filesystem::path& folder,
                                                 const ShadowAsset& asset,
                                                 nlohmann::json& skipped) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".exr")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::filesystem::path> usable;
  for (const auto& file : files) {
    try {
      CoverageTable table(file);
      require_table_serves_a_light(table, asset);
      usable.push_back(file);
    } catch (const InputError& error) {
      skipped.push_back({{"file", file.string()}, {"reason", error.what()}});
    }
  }
  return usable;
}

void run_bench_command(BenchCommand& command) {
  RenderOptions size;
  parse_size(command.size, size);
  command.bench.width = size.width;
  command.bench.height = size.height;
  command.bench.output = command.output;
  const ShadowAsset asset = read_shadow_asset(command.scene);
  if (asset.lights.empty())
    throw InputError(command.scene.string() +
                     ": the scene has no lights, so it has no shadows to bench");
  const ShadowAsset growth = command.growth.empty() ? asset : read_shadow_asset(command.growth);
  nlohmann::json skipped = nlohmann::json::array();
  if (!command.tables.empty())
    for (auto& file : usable_tables(command.tables, asset, skipped))
      command.bench.tables.push_back(file);
  command.bench.camera = camera_for(drawn_bounds(asset), command.camera, command.fov);
  if (!command.planar_texture.empty()) {
    command.bench.planar_texture_png = read_file_bytes(command.planar_texture);
    command.bench.planar_texture_name = command.planar_texture.filename().string();
    load_light_texture(command.planar_texture);  // refuses a texture that does not decode
  }
  HeadlessContext context;
  nlohmann::json report = run_bench(asset, command.bench);
  report["renderer"] = context.renderer();
  report["skippedTables"] = skipped;
  for (const auto& run : report["runs"]) {
    std::printf("%-38s %9.2f ms  RMS %.4f  max %.3f  %6.2f%% over 0.05  %4zu draw calls\n",
                run["method"].get<std::string>().c_str(), run["frameMilliseconds"].get<double>(),
                run["rms"].get<double>(), run["max"].get<double>(),
                100 * run["shareOver0.05"].get<double>(), run["drawCalls"].get<size_t>());
  }
  const auto& planar = report["targets"]["planarLights"]["wedgePassWith4dTable"];
  std::printf(
      "planar: %s wedge pass with the 4D table %.2f ms against the sphere light's %.2f ms: "
      "%.2fx (target <= 1.5x)\n",
      planar["light"].get<std::string>().c_str(), planar["tableMilliseconds"].get<double>(),
      planar["sphereMilliseconds"].get<double>(), planar["ratio"].get<double>());
  const auto& analytic = report["targets"]["planarLights"]["analyticAgainst4dTable"];
  std::printf("planar: %s wedge pass with E from %s over the 4D table's: %.2fx\n",
              analytic["light"].get<std::string>().c_str(),
              analytic["coverage"].get<std::string>().c_str(), analytic["ratio"].get<double>());
  const auto& cost = report["targets"]["wedgePassOverHardPass"];
  std::printf("wedge pass %.2f ms against hard pass %.2f ms: %.2fx (target <= 3x)\n",
              cost["wedgeBatchedPassMilliseconds"].get<double>(),
              cost["hardPassMilliseconds"].get<double>(), cost["ratio"].get<double>());
  const auto& against = report["targets"]["wedgeBatchedAgainstReference"];
  if (against["equalError"].contains("skipped"))
    std::printf("equal-error reference skipped: %s\n",
                against["equalError"]["skipped"].get<std::string>().c_str());
  for (const char* pick : {"series", "equalError"}) {
    if (!against.contains(pick) || against[pick].contains("skipped")) continue;
    const auto& r = against[pick];
    std::printf(
        "wedge-batched (RMS %.4f) against %s (RMS %.4f, %.1f ms, %s): %.1fx faster in "
        "shadow work, %.1fx in whole frames (target >= 100x)\n",
        against["wedgeBatchedRms"].get<double>(), r["reference"].get<std::string>().c_str(),
        r["rms"].get<double>(), r["tracingMilliseconds"].get<double>(),
        std::string(pick) == "series" ? "cheapest series run at no larger error"
                                      : "interpolated on its error curve",
        r["speedupShadowWork"].get<double>(), r["speedupWholeFrame"].get<double>());
  }
  if (!against.contains("series"))
    std::printf("wedge-batched is more accurate than every reference run\n");
  const auto& fused = report["targets"]["wedgeFused"];
  for (const auto& row : fused["bySamples"]) {
    std::printf(
        "wedge-fused-%-3d shadow pass %.2f ms, %.2fx wedge-batched's frame by frame "
        "(target <= 2x; %.2fx between the runs), RMS %+.4f against it (target <= +0.002)",
        row["samples"].get<int>(), row["shadowPassMilliseconds"].get<double>(),
        row["shadowPassOverWedgeBatched"].get<double>(),
        row["shadowPassOverWedgeBatchedSeparateRuns"].get<double>(),
        row["rmsOverWedgeBatched"].get<double>());
    if (row.contains("reference"))
      std::printf(", %.1fx faster than the reference at its error (%.0f rays, interpolated)\n",
                  row["reference"]["speedupShadowWork"].get<double>(),
                  row["reference"]["samples"].get<double>());
    else
      std::printf(", more accurate than every reference run\n");
  }
  BenchOptions growth_options = command.bench;
  growth_options.camera = default_camera(growth.tree.bounds);
  std::optional<ShadowAsset> growth_lod;
  if (!command.growth_lod.empty()) growth_lod = read_shadow_asset(command.growth_lod);
  report["growth"] = run_growth_bench(growth, growth_options, growth_lod ? &*growth_lod : nullptr);
  if (growth_lod) report["shadowLod"] = lod_summaries(report["growth"]);
  for (const auto& row : report["growth"])
    std::printf(
        "growth: %-14s %3zu casters %5zu wedges %9.2f ms (shadow pass %8.2f ms) %5zu draw "
        "calls\n",
        row["method"].get<std::string>().c_str(), row["casters"].get<size_t>(),
        row["wedges"].get<size_t>(), row["frameMilliseconds"].get<double>(),
        row["shadowPassMilliseconds"].get<double>(), row["drawCalls"].get<size_t>());
  if (report.contains("shadowLod"))
    for (const auto& lod : report["shadowLod"]["methods"])
      std::printf(
          "shadow LOD, %-13s %zu wedges off, %zu auto (%.2fx fewer, target >= %gx: %s), shadow "
          "pass %.2f against %.2f ms: %.2fx faster\n",
          lod["method"].get<std::string>().c_str(), lod["off"]["wedges"].get<size_t>(),
          lod["auto"]["wedges"].get<size_t>(), lod["wedgesOffOverAuto"].get<double>(),
          kLodWedgesTarget,
          lod["wedgesOffOverAuto"].get<double>() >= kLodWedgesTarget ? "met" : "MISSED",
          lod["off"]["shadowPassMilliseconds"].get<double>(),
          lod["auto"]["shadowPassMilliseconds"].get<double>(),
          lod["shadowPassOffOverAuto"].get<double>());
  std::printf("charts: %s, %s\n", (command.output / "speed_vs_accuracy.png").string().c_str(),
              (command.output / "frame_time_vs_wedges.png").string().c_str());
  write_json_report(command.json, report);
  const std::vector<std::string> missed = missed_bench_targets(report["targets"]);
  for (const std::string& target : missed) std::printf("target missed: %s\n", target.c_str());
  if (command.check_targets && !missed.empty())
    throw VerificationError(std::to_string(missed.size()) + " bench targets missed");
}

}  // namespace

// `wedgeview bench SCENE -o DIR`: a command of its own, dispatched on the first word, since
// the render command's positional scene would otherwise take the word "bench".
int bench_main(int argc, char** argv) {
  CLI::App app{"wedgeview bench: every method against the reference, error against frame time"};
  BenchCommand bench;
  add_common_flags(app, "wedgeview", WEDGE_VERSION);
  app.add_option("scene", bench.scene, "a meshprep shadow asset (.glb)")
      ->required()
      ->check(input_file());
  app.add_option("-o,--output", bench.output, "output folder")
      ->capture_default_str()
      ->check(output_folder("--output"));
  app.add_option("--size", bench.size, "frame size WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--camera", bench.camera, "eye and target in metres, ex,ey,ez,tx,ty,tz");
  app.add_option("--fov", bench.fov, "vertical field of view in degrees (default 50)")
      ->check(finite_within(1.0, 170.0));
  app.add_option("--frames", bench.bench.frames, "timed frames per GPU method")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--truth-samples", bench.bench.truth_samples,
                 "reference rays per pixel for the truth")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  app.add_option("--table", bench.bench.tables,
                 "a sphere3d or disk ama4d table: adds wedge-loop and wedge-batched runs with "
                 "its coverage (repeatable)")
      ->check(input_file());
  app.add_option("--tables", bench.tables,
                 "a folder of lutgen tables: every usable one as with --table, the others "
                 "listed as skipped in the report")
      ->check(input_folder());
  app.add_option("--planar-texture", bench.planar_texture,
                 "a PNG light texture for the planar-light runs' textured rectangle (without "
                 "it only the uniform one runs)")
      ->check(CLI::ExistingFile);
  app.add_option("--growth", bench.growth,
                 "the asset whose first 1, 2, 4 ... casters chart frame time against wedge "
                 "count (default: the bench scene)")
      ->check(input_file());
  app.add_option("--growth-lod", bench.growth_lod,
                 "the growth scene built with meshprep build --shadow-lod: its prefixes join "
                 "the growth chart as each penumbra-wedge method's +lod series, LOD off against "
                 "auto in wedges and shadow-pass time")
      ->check(input_file());
  app.add_option("--json", bench.json, "write the report as JSON")
      ->check(output_file({".json"}, "--json"));
  app.add_flag("--check-targets", bench.check_targets,
               "exit 3 when a cost target is missed (without it the targets are reported)");
  app.callback([&bench] { run_bench_command(bench); });
  return run_cli(app, argc - 1, argv + 1, "wedgeview bench");
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "bench") return bench_main(argc, argv);
  // wedgeview's one subcommand is dispatched by hand, so a typo of it is caught here,
  // before it is taken for a scene file that does not exist.
  if (argc > 1 && argv[1][0] != '-' && !std::filesystem::exists(argv[1]) &&
      !nearest_word(argv[1], {"bench"}).empty()) {
    std::fprintf(stderr,
                 "wedgeview: error: unknown command '%s'; did you mean 'bench'?\n"
                 "Run with --help for more information.\n",
                 argv[1]);
    return static_cast<int>(ExitCode::usage);
  }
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
  app.add_option("--method", command.render.method,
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
  app.add_option("--samples", command.render.samples, "ray-traced rays per pixel and light")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  app.add_option("--trace", command.trace,
                 "reference: the casters' meshes its rays meet, render (the truth) or shadow "
                 "(the shadow proxies of meshprep --shadow-lod, as the wedge methods extrude "
                 "them: against the truth, a proxy's own error apart from any method's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"render", "shadow"}));
  app.add_option("--fused-samples", command.render.fused.samples,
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
      "--no-horizon", [&command] { command.render.horizon = false; },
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
