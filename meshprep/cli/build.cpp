// `meshprep build INPUT... -o OUTDIR`: one asset per input scene, inputs in parallel.
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <iostream>
#include <set>

#include "formats/errors.h"
#include "formats/json_report.h"
#include "meshprep/cli/commands.h"
#include "meshprep/report.h"
#include "meshprep/scene_build.h"

namespace wedge::meshprep::cli {

namespace {

struct BuildCommand {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output, json;
  BuildOptions options;
  bool no_repair = false, draco = false, verbose = false;
  int threads = 1;
};

struct SceneResult {
  SceneReport report;
  BuildFigures figures;
  std::string error;
  ExitCode code = ExitCode::ok;
};

SceneResult build_one(const BuildCommand& command, const std::filesystem::path& input) {
  SceneResult result;
  try {
    ShadowAsset named = build_scene(input, command.options, result.report);
    named.generator = std::string("wedgebake meshprep ") + WEDGE_VERSION;
    const std::filesystem::path file = command.output / (input.stem().string() + ".glb");
    AssetWriteOptions write;
    write.draco = command.draco;
    result.figures.asset_bytes = write_shadow_asset(named, file, write);
  } catch (const WedgeError& error) {
    result.error = error.what();
    result.code = error.code();
  }
  result.figures.peak_memory_bytes = peak_memory_bytes();
  return result;
}

void run(const BuildCommand& command) {
  std::set<std::string> stems;
  for (const auto& input : command.inputs) {
    if (!stems.insert(input.stem().string()).second)
      throw UsageError("two inputs would both write " + input.stem().string() + ".glb; rename one");
  }
  BuildCommand prepared = command;
  prepared.options.casters.repair = !command.no_repair;
  std::vector<SceneResult> results(command.inputs.size());
  // Inputs are independent, so any thread count gives the same bytes (ARCHITECTURE.md,
  // "Determinism").
  tbb::task_arena arena(command.threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, command.inputs.size(),
                      [&](size_t i) { results[i] = build_one(prepared, command.inputs[i]); });
  });
  nlohmann::json report = nlohmann::json::array();
  for (const SceneResult& result : results) {
    if (!result.error.empty()) {
      std::fprintf(stderr, "meshprep: error: %s\n", result.error.c_str());
      if (exit_code() == 0) exit_code() = static_cast<int>(result.code);
      report.push_back({{"source", result.report.source}, {"error", result.error}});
      continue;
    }
    print_scene_summary(stdout, result.report, result.figures, command.verbose);
    report.push_back(scene_report_json(result.report, result.figures));
  }
  write_json_report(command.json, {{"scenes", report}});
}

}  // namespace

void add_build_command(CLI::App& app) {
  auto command = std::make_shared<BuildCommand>();
  CLI::App* build = app.add_subcommand("build", "build one shadow asset (.glb) per input scene");
  build->add_option("inputs", command->inputs, ".obj .ply .off .stl .gltf .glb .drc files")
      ->required()
      ->check(CLI::ExistingFile);
  build->add_option("-o,--output", command->output, "output folder")->required();
  build->add_option("--json", command->json, "write the summary as JSON");
  build->add_option("-j,--jobs", command->threads, "inputs processed in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  build->add_option("--leaf", command->options.leaf_size, "scene-tree leaf size in metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  build
      ->add_option("--light-radius", command->options.import.default_light_radius,
                   "radius in metres of lights without extras.radius")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  build
      ->add_option("--max-triangles", command->options.import.max_triangles,
                   "refuse inputs with more triangles")
      ->capture_default_str();
  build->add_flag("--no-repair", command->no_repair, "fail on defects instead of repairing them");
  build->add_flag("--strict", command->options.casters.strict,
                  "fail when any repair would be needed");
  build->add_flag("--allow-open", command->options.casters.allow_open,
                  "write meshes that cannot be closed, marked open");
  build->add_flag("--check-self-intersections", command->options.casters.check_self_intersections,
                  "fail when self-intersections remain");
  build->add_flag("--draco", command->draco,
                  "compress shadow meshes with KHR_draco_mesh_compression");
  build->add_flag("-v,--verbose", command->verbose,
                  "also print each repair step's counts and each loop table");
  build->callback([command] { run(*command); });
}

int& exit_code() {
  static int code = 0;
  return code;
}

}  // namespace wedge::meshprep::cli
