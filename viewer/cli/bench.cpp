// `wedgeview bench SCENE.glb -o DIR`: every method against the Embree reference, error
// against frame time, the growth chart and the cost targets (viewer/bench/bench.h), printed
// and written as JSON.
#include "viewer/bench/bench.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/cli_main.h"
#include "core/file_io.h"
#include "core/json_report.h"
#include "formats/light_texture.h"
#include "viewer/bench/report_text.h"
#include "viewer/cli/commands.h"
#include "viewer/gl/context.h"
#include "viewer/interactive.h"
#include "viewer/methods/method_registry.h"
#include "viewer/scene/table_manifest.h"

namespace wedge::viewer::cli {

namespace {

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
                                                 std::vector<SkippedTable>& skipped) {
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
      skipped.push_back({file.string(), error.what()});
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
  std::vector<SkippedTable> skipped;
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
  BenchReport report = run_bench(asset, command.bench);
  report.renderer = context.renderer();
  report.skipped_tables = skipped;
  print_bench_summary(report, stdout);
  BenchOptions growth_options = command.bench;
  growth_options.camera = default_camera(growth.tree.bounds);
  std::optional<ShadowAsset> growth_lod;
  if (!command.growth_lod.empty()) growth_lod = read_shadow_asset(command.growth_lod);
  report.growth = run_growth_bench(growth, growth_options, growth_lod ? &*growth_lod : nullptr);
  if (growth_lod) report.shadow_lod = shadow_lod_summary(report.growth);
  print_growth_summary(report, stdout);
  std::printf("charts: %s, %s\n", (command.output / "speed_vs_accuracy.png").string().c_str(),
              (command.output / "frame_time_vs_wedges.png").string().c_str());
  write_json_report(command.json, to_json(report));
  const std::vector<std::string> missed = missed_bench_targets(report.targets);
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
