// `meshprep plan INPUT... -o build.ninja --assets DIR --cache DIR`: the Ninja file of
// meshprep/build_plan.h, written atomically.
#include <memory>

#include "core/atomic_file.h"
#include "meshprep/build_plan.h"
#include "meshprep/cli/commands.h"

namespace wedge::meshprep::cli {

namespace {

struct PlanCommand {
  BuildPlan plan;
  std::filesystem::path output;
};

void run(PlanCommand command) {
  // Jobs run this very meshprep, wherever the plan is run from.
  command.plan.meshprep = std::filesystem::read_symlink("/proc/self/exe");
  write_text_atomically(command.output, ninja_plan(command.plan));
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto command = std::make_shared<PlanCommand>();
  CLI::App* plan = app.add_subcommand(
      "plan", "write a Ninja file with one `meshprep build` job per scene over a shared cache");
  plan->add_option("inputs", command->plan.inputs, ".obj .ply .off .stl .gltf .glb .drc files")
      ->required()
      ->check(input_file());
  plan->add_option("-o,--output", command->output, "the Ninja file (build.ninja)")
      ->required()
      ->check(output_file({".ninja"}, "--output"));
  plan->add_option("--assets", command->plan.assets, "the folder each job writes its asset to")
      ->required()
      ->check(output_folder("--assets"));
  plan->add_option("--cache", command->plan.cache, "the caster cache every job shares")
      ->required()
      ->check(output_folder("--cache"));
  plan->add_option("--build-flags", command->plan.build_flags,
                   "more `meshprep build` flags for every job, as shell words "
                   "(e.g. \"--shadow-lod auto --draco\")");
  plan->callback([command] { run(*command); });
}

}  // namespace wedge::meshprep::cli
