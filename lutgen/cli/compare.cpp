// `lutgen compare SCENE.json`: every method against ray-traced truth.
#include "lutgen/compare.h"

#include <iostream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "lutgen/cli/commands.h"

namespace wedge::cli {

void add_compare_command(CLI::App& app) {
  struct Options {
    std::filesystem::path scene, csv, json;
    std::vector<std::filesystem::path> tables;
    int strata = 48;
    int fused_samples = 64;
    double max_error = -1;
  };
  auto options = std::make_shared<Options>();
  CLI::App* compare = app.add_subcommand(
      "compare", "evaluate every method on a scene and compare with ray-traced ground truth");
  compare->add_option("scene", options->scene, "scene JSON (docs/scenes.md section 7)")
      ->required()
      ->check(input_file());
  compare
      ->add_option("--table", options->tables,
                   "a baked table to evaluate (repeatable): sphere3d or disk ama4d for a sphere "
                   "light, ama4d of the light's shape for a planar one")
      ->check(input_file());
  compare->add_option("--csv", options->csv, "write per-point values as CSV")
      ->check(output_file({".csv"}, "--csv"));
  compare->add_option("--json", options->json, "write the per-method summary as JSON")
      ->check(output_file({".json"}, "--json"));
  compare
      ->add_option("--strata", options->strata,
                   "ground truth uses strata x strata stratified samples per point (of the "
                   "sphere light's cone, or of the planar light's area)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  compare
      ->add_option("--fused-samples", options->fused_samples,
                   "light samples of the common-fused column (depth-complexity sampling, "
                   "docs/scenes.md section 10)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  compare
      ->add_option("--max-error", options->max_error,
                   "exit 3 when common-exact's penumbra RMS error exceeds this")
      ->check(finite_non_negative());
  compare->callback([options] {
    const Scene scene = load_scene(options->scene);
    const MethodSet set = build_method_set(scene.planar_light ? std::vector<std::filesystem::path>{}
                                                              : options->tables);
    std::vector<ComparedMethod> methods;
    if (scene.planar_light) {
      methods = build_planar_methods(*scene.planar_light, options->tables);
      add_fused_method(methods, scene, options->fused_samples);
    } else {
      methods = sphere_light_methods(scene, set, options->fused_samples);
    }
    const CompareResult result = run_compare(scene, methods, options->strata);
    std::cout << options->scene.string() << ": " << result.to_text();
    if (!options->csv.empty()) write_text_atomically(options->csv, result.csv());
    nlohmann::json json = result.to_json();
    json["scene"] = options->scene.string();
    write_json_report(options->json, json);
    if (options->max_error >= 0 && result.errors.front().penumbra.rms > options->max_error) {
      throw VerificationError(options->scene.string() + ": common-exact penumbra RMS " +
                              std::to_string(result.errors.front().penumbra.rms) + " > " +
                              std::to_string(options->max_error));
    }
  });
}

}  // namespace wedge::cli
