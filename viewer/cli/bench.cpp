// `wedgeview bench SCENE.glb -o DIR`: every method against the Embree reference, error
// against frame time, the growth chart and the cost targets (viewer/bench/bench.h), printed
// and written as JSON.
#include "viewer/bench/bench.h"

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
      "%.2fx (target <= %gx)\n",
      planar["light"].get<std::string>().c_str(), planar["tableMilliseconds"].get<double>(),
      planar["sphereMilliseconds"].get<double>(), planar["ratio"].get<double>(),
      kPlanarTablePassLimit);
  const auto& analytic = report["targets"]["planarLights"]["analyticAgainst4dTable"];
  std::printf("planar: %s wedge pass with E from %s over the 4D table's: %.2fx\n",
              analytic["light"].get<std::string>().c_str(),
              analytic["coverage"].get<std::string>().c_str(), analytic["ratio"].get<double>());
  const auto& cost = report["targets"]["wedgePassOverHardPass"];
  std::printf("wedge pass %.2f ms against hard pass %.2f ms: %.2fx (target <= %gx)\n",
              cost["wedgeBatchedPassMilliseconds"].get<double>(),
              cost["hardPassMilliseconds"].get<double>(), cost["ratio"].get<double>(),
              kWedgePassOverHardPassLimit);
  const auto& against = report["targets"]["wedgeBatchedAgainstReference"];
  if (against["equalError"].contains("skipped"))
    std::printf("equal-error reference skipped: %s\n",
                against["equalError"]["skipped"].get<std::string>().c_str());
  for (const char* pick : {"series", "equalError"}) {
    if (!against.contains(pick) || against[pick].contains("skipped")) continue;
    const auto& r = against[pick];
    std::printf(
        "wedge-batched (RMS %.4f) against %s (RMS %.4f, %.1f ms, %s): %.1fx faster in "
        "shadow work, %.1fx in whole frames (target >= %gx)\n",
        against["wedgeBatchedRms"].get<double>(), r["reference"].get<std::string>().c_str(),
        r["rms"].get<double>(), r["tracingMilliseconds"].get<double>(),
        std::string(pick) == "series" ? "cheapest series run at no larger error"
                                      : "interpolated on its error curve",
        r["speedupShadowWork"].get<double>(), r["speedupWholeFrame"].get<double>(),
        kReferenceSpeedupLimit);
  }
  if (!against.contains("series"))
    std::printf("wedge-batched is more accurate than every reference run\n");
  const auto& fused = report["targets"]["wedgeFused"];
  for (const auto& row : fused["bySamples"]) {
    std::printf(
        "wedge-fused-%-3d shadow pass %.2f ms, %.2fx wedge-batched's frame by frame "
        "(target <= %gx; %.2fx between the runs), RMS %+.4f against it (target <= %+g)",
        row["samples"].get<int>(), row["shadowPassMilliseconds"].get<double>(),
        row["shadowPassOverWedgeBatched"].get<double>(), kFusedPassOverBatchedLimit,
        row["shadowPassOverWedgeBatchedSeparateRuns"].get<double>(),
        row["rmsOverWedgeBatched"].get<double>(), kFusedRmsRiseLimit);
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

}  // namespace wedge::viewer::cli
