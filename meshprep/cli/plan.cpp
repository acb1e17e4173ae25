// `meshprep plan INPUT... -o build.ninja --assets DIR [--cache DIR]`: the Ninja file of
// meshprep/build_plan.h, written atomically once its --build-flags parse as
// `meshprep build`'s own.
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

// Parses the jobs' command line, the first input's, with `meshprep build`'s own parser and
// the checks of its values (BuildMode::parse_only builds nothing): a typo in --build-flags
// is a usage error now, not a failed job when ninja runs.
void check_build_flags(const BuildPlan& plan) {
  if (plan.build_flags.empty()) return;
  CLI::App parser{"meshprep"};
  add_common_flags(parser, "meshprep", WEDGE_VERSION);
  add_build_command(parser, BuildMode::parse_only);
  std::vector<std::string> words = {"meshprep", "build", plan.inputs.front().string(), "-o",
                                    plan.assets.string()};
  for (std::string& word : shell_words(plan.build_flags, "--build-flags"))
    words.push_back(std::move(word));
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  const int argc = static_cast<int>(argv.size());
  const std::string what = "--build-flags '" + plan.build_flags + "': ";
  if (const std::string hint = typo_hint(parser, argc, argv.data(), true); !hint.empty())
    throw UsageError(what + hint);
  try {
    parser.parse(argc, argv.data());
  } catch (const CLI::ParseError& error) {
    throw UsageError(what + error.what());
  }
}

void run(PlanCommand command) {
  command.plan.folder = command.output.has_parent_path() ? command.output.parent_path() : ".";
  check_build_flags(command.plan);
  write_text_atomically(command.output, ninja_plan(command.plan));
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto command = std::make_shared<PlanCommand>();
  CLI::App* plan = app.add_subcommand(
      "plan",
      "write a Ninja file with one `meshprep build` job per scene, every path relative "
      "to its folder (run it with `ninja -C FOLDER`)");
  plan->add_option("inputs", command->plan.inputs, ".obj .ply .off .stl .gltf .glb .drc files")
      ->required()
      ->check(input_file());
  plan->add_option("-o,--output", command->output, "the Ninja file (build.ninja)")
      ->required()
      ->check(output_file({".ninja"}, "--output"));
  plan->add_option("--assets", command->plan.assets, "the folder each job writes its asset to")
      ->required()
      ->check(output_folder("--assets"));
  plan->add_option("--cache", command->plan.cache,
                   "a caster cache every job shares (default: none)")
      ->check(output_folder("--cache"));
  plan->add_option("--meshprep", command->plan.meshprep,
                   "the meshprep each job runs: a name found on PATH when ninja runs, or a path")
      ->capture_default_str();
  plan->add_option("--build-flags", command->plan.build_flags,
                   "more `meshprep build` flags for every job, as shell words "
                   "(e.g. \"--shadow-lod auto --draco\"), checked now");
  plan->callback([command] { run(*command); });
}

}  // namespace wedge::meshprep::cli
