// lutgen: bakes, verifies, fits, compares and charts penumbra-wedge coverage tables.
#include "core/cli_main.h"
#include "lutgen/cli/commands.h"
#include "lutgen/version.h"

int main(int argc, char** argv) {
  CLI::App app{"lutgen: coverage lookup tables for penumbra-wedge soft shadows\n" +
               wedge::generator_string()};
  wedge::add_common_flags(app, "lutgen", WEDGE_VERSION);
  app.require_subcommand(1);
  wedge::cli::add_bake_command(app);
  wedge::cli::add_verify_command(app);
  wedge::cli::add_fit_command(app);
  wedge::cli::add_compare_command(app);
  wedge::cli::add_chart_command(app);
  return wedge::run_cli(app, argc, argv, "lutgen");
}
