// `meshprep build INPUT... -o OUTDIR`: one asset per input scene, inputs in parallel.
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/json_report.h"
#include "meshprep/cli/commands.h"
#include "meshprep/report.h"
#include "meshprep/scene_build.h"

namespace wedge::meshprep::cli {

namespace {

struct BuildCommand {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output, json;
  BuildOptions options;
  std::vector<std::string> lights;
  std::string shadow_lod = "off";
  double shadow_lod_error = kLodVisibilityError;
  bool no_repair = false, draco = false, stored_shadow_meshes = false, verbose = false,
       allow_open = false;
  int threads = 1;
};

// "--light x,y,z,radius[,range]": a static point light in metres, named by its place
// on the command line.
ImportedLight parse_light(const std::string& text, size_t index) {
  const std::vector<double> values = comma_separated_numbers(text, "--light");
  if (values.size() != 4 && values.size() != 5)
    throw UsageError("--light " + text + ": expected x,y,z,radius or x,y,z,radius,range");
  if (!(values[3] > 0)) throw UsageError("--light " + text + ": the radius must be positive");
  if (values.size() == 5 && values[4] < 0)
    throw UsageError("--light " + text + ": the range must not be negative");
  ImportedLight light;
  light.name = "cli-light-" + std::to_string(index + 1);
  light.position = {values[0], values[1], values[2]};
  light.radius = values[3];
  light.radius_source = "--light";
  light.range = values.size() == 5 ? values[4] : 0;
  return light;
}

struct SceneResult {
  SceneReport report;
  BuildFigures figures;
  std::string error;
  ExitCode code = ExitCode::ok;
};

// True when -o names the asset file of a single input, not a folder.
bool names_one_file(const std::filesystem::path& output) {
  std::error_code ec;
  return lowercase_extension(output) == ".glb" && !std::filesystem::is_directory(output, ec);
}

// -o FILE.glb (one input) or -o DIR (any number), checked before any work.
CLI::Validator asset_output() {
  return CLI::Validator(
      [](std::string& text) {
        const std::filesystem::path path = text;
        std::error_code ec;
        if (names_one_file(path)) {
          check_output_file(path, {".glb"}, "--output", cli_settings().mkdir);
        } else if (path.has_extension() && !std::filesystem::is_directory(path, ec)) {
          throw UsageError("--output " + text + ": expected a .glb file or a folder, found '" +
                           lowercase_extension(path) + "'");
        } else {
          check_output_folder(path, "--output", cli_settings().mkdir);
        }
        return std::string();
      },
      "FILE.glb|DIR");
}

SceneResult build_one(const BuildCommand& command, const std::filesystem::path& input) {
  SceneResult result;
  try {
    AssetWriteOptions write;
    write.draco = command.draco;
    if (command.stored_shadow_meshes) write.layout = ShadowMeshLayout::stored;
    BuildOptions options = command.options;
    options.casters.shadow_mesh = write.written_layout() == ShadowMeshLayout::stored;
    ShadowAsset named = build_scene(input, options, result.report);
    named.generator = std::string("wedgebake meshprep ") + WEDGE_VERSION;
    const std::filesystem::path file = names_one_file(command.output)
                                           ? command.output
                                           : command.output / (input.stem().string() + ".glb");
    std::optional<EncodedAsset> encoded;
    {
      StageTimer timer(result.report.times.encode, "meshprep " + result.report.source + ": encode");
      encoded.emplace(named, write);
    }
    StageTimer timer(result.report.times.write, "meshprep " + result.report.source + ": write");
    result.figures.asset_bytes = encoded->write(file);
  } catch (const WedgeError& error) {
    result.error = error.what();
    result.code = error.code();
  } catch (const std::exception& error) {  // a library's own failure on this input
    result.error = input.string() + ": " + error.what();
    result.code = ExitCode::bad_input;
  }
  result.figures.peak_memory_bytes = peak_memory_bytes();
  return result;
}

// The command with its flags' values parsed into options (lights, --shadow-lod); throws
// UsageError for a value that parses as no option does.
BuildCommand prepared_command(const BuildCommand& command) {
  if (names_one_file(command.output) && command.inputs.size() != 1)
    throw UsageError("-o " + command.output.string() + " names one file, but " +
                     std::to_string(command.inputs.size()) +
                     " inputs were given; pass a folder to -o");
  std::set<std::string> stems;
  for (const auto& input : command.inputs) {
    if (!stems.insert(input.stem().string()).second)
      throw UsageError("two inputs would both write " + input.stem().string() + ".glb; rename one");
  }
  BuildCommand prepared = command;
  prepared.options.casters.repair = !command.no_repair;
  if (command.allow_open) prepared.options.casters.on_open = OnOpen::open;
  for (size_t i = 0; i < command.lights.size(); ++i)
    prepared.options.lights.push_back(parse_light(command.lights[i], i));
  prepared.options.shadow_lod = parse_shadow_lod(command.shadow_lod);
  prepared.options.shadow_lod.visibility_error = command.shadow_lod_error;
  return prepared;
}

void run(const BuildCommand& command) {
  const BuildCommand prepared = prepared_command(command);
  std::vector<SceneResult> results(command.inputs.size());
  // Inputs are independent, so any thread count gives the same bytes (docs/architecture.md,
  // "Determinism").
  // The global limit first: an arena wider than TBB's worker pool only prints a warning.
  tbb::global_control width(tbb::global_control::max_allowed_parallelism,
                            static_cast<size_t>(command.threads));
  tbb::task_arena arena(command.threads);
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, command.inputs.size(),
                      [&](size_t i) { results[i] = build_one(prepared, command.inputs[i]); });
  });
  // A run with a failed input writes nothing (cli_main.h stages every output): each
  // failure is reported, then the first one's exit code ends the run.
  std::vector<const SceneResult*> failed;
  for (const SceneResult& result : results)
    if (!result.error.empty()) failed.push_back(&result);
  if (failed.size() == 1 && results.size() == 1)
    throw WedgeError(failed[0]->code, failed[0]->error);
  if (!failed.empty()) {
    for (const SceneResult* result : failed)
      std::fprintf(stderr, "meshprep: error: %s\n", result->error.c_str());
    throw WedgeError(failed[0]->code, std::to_string(failed.size()) + " of " +
                                          std::to_string(results.size()) +
                                          " inputs failed; nothing was written");
  }
  nlohmann::json report = nlohmann::json::array();
  for (const SceneResult& result : results) {
    print_scene_summary(stdout, result.report, result.figures, command.verbose);
    report.push_back(scene_report_json(result.report, result.figures));
  }
  write_json_report(command.json, {{"scenes", report}});
}

}  // namespace

void add_build_command(CLI::App& app, BuildMode mode) {
  auto command = std::make_shared<BuildCommand>();
  CLI::App* build = app.add_subcommand("build", "build one shadow asset (.glb) per input scene");
  build->add_option("inputs", command->inputs, ".obj .ply .off .stl .gltf .glb .drc files")
      ->required()
      ->check(input_file());
  build
      ->add_option("-o,--output", command->output,
                   "output: FILE.glb for one input, or a folder (one INPUT_STEM.glb each)")
      ->required()
      ->check(asset_output());
  build->add_option("--json", command->json, "write the summary as JSON")
      ->check(output_file({".json"}, "--json"));
  build->add_option("-j,--jobs", command->threads, "inputs processed in parallel")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  build->add_option("--leaf", command->options.leaf_size, "scene-tree leaf size in metres")
      ->capture_default_str()
      ->check(finite_positive());
  build
      ->add_option("--light-radius", command->options.import.default_light_radius,
                   "radius in metres of lights without extras.radius (on the node or the light)")
      ->capture_default_str()
      ->check(finite_positive());
  build
      ->add_option("--max-triangles", command->options.import.max_triangles,
                   "refuse inputs with more triangles")
      ->capture_default_str();
  build->add_flag("--lenient", command->options.import.lenient,
                  "drop corrupt elements (non-finite coordinates, indices past the vertices, "
                  "faces a header declares but the file lacks) with a warning, instead of "
                  "refusing the file");
  build->add_flag("--no-repair", command->no_repair, "fail on defects instead of repairing them");
  build->add_flag("--strict", command->options.casters.strict,
                  "fail when any repair would be needed");
  build
      ->add_option("--on-open", command->options.casters.on_open,
                   "meshes that cannot be closed into solids (window panes, cards, open "
                   "CAD parts): slab (cast two-sided as drawn, thickened into a thin closed "
                   "slab), fail (after listing all), skip (keep as receivers), open (write "
                   "marked open)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, OnOpen>{{"fail", OnOpen::fail},
                                                                        {"skip", OnOpen::skip},
                                                                        {"open", OnOpen::open},
                                                                        {"slab", OnOpen::slab}},
                                          CLI::ignore_case))
      ->option_text("TEXT:{slab,fail,skip,open}=slab");
  build->add_flag("--allow-open", command->allow_open, "the same as --on-open open");
  build->add_flag("--ground", command->options.ground,
                  "add a receiver plane under the scene (below its lowest point, facing +Y), "
                  "sized to catch the shadows of its lights: for a single model with nothing "
                  "to cast on");
  build->add_option("--light", command->lights,
                    "add a static point light at x,y,z metres with a radius (and a range) in "
                    "metres: x,y,z,radius[,range]; repeatable");
  build
      ->add_option("--cache", command->options.cache,
                   "a folder of prepared casters, shared safely between jobs, processes and "
                   "machines: unchanged casters are read from it, new ones stored")
      ->check(output_folder("--cache"));
  build
      ->add_option("--shadow-lod", command->shadow_lod,
                   "shadow proxies inside the casters: auto (a tolerance from the lights and "
                   "where shadows fall, docs/shadow-lod.md), off, or a tolerance in metres")
      ->capture_default_str();
  build
      ->add_option("--shadow-lod-error", command->shadow_lod_error,
                   "--shadow-lod auto: the largest change of a receiver's visible fraction that "
                   "a shadow proxy may cause, per light, for receivers as far behind a caster "
                   "as the light is in front (nearer ones, with narrower penumbrae, may "
                   "change more, docs/shadow-lod.md)")
      ->capture_default_str()
      ->check(finite_within(1e-6, 1.0));
  build->add_flag("--check-self-intersections", command->options.casters.check_self_intersections,
                  "fail when self-intersections remain");
  build->add_flag("--draco", command->draco,
                  "compress shadow meshes with KHR_draco_mesh_compression (implies "
                  "--stored-shadow-meshes)");
  build->add_flag("--stored-shadow-meshes", command->stored_shadow_meshes,
                  "write version 3 assets, which store each caster's edge table and 4t-triangle "
                  "shadow mesh as drawn, for readers that do not derive them (about 10x the "
                  "bytes of the default version 4)");
  build->add_flag("-v,--verbose", command->verbose,
                  "also print each repair step's counts and each loop table");
  build->callback([command, mode] {
    if (mode == BuildMode::parse_only)
      prepared_command(*command);
    else
      run(*command);
  });
}

}  // namespace wedge::meshprep::cli
