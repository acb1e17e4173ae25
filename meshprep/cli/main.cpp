// meshprep: model exports -> shadow assets (.glb) with closed shadow meshes, adjacency,
// silhouette loops and the scene tree; `info` and `check` read them back.
#include "core/cli_main.h"
#include "meshprep/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"meshprep: shadow assets for penumbra-wedge soft shadows"};
  wedge::add_common_flags(app, "meshprep", WEDGE_VERSION);
  app.require_subcommand(1);
  wedge::meshprep::cli::add_build_command(app);
  wedge::meshprep::cli::add_info_command(app);
  wedge::meshprep::cli::add_check_command(app);
  wedge::meshprep::cli::add_plan_command(app);
  return wedge::run_cli(app, argc, argv, "meshprep");
}
