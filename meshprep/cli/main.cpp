// meshprep: model exports -> shadow assets (.glb) with closed shadow meshes, adjacency,
// silhouette loops and the scene tree; `info` and `check` read them back.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "formats/errors.h"
#include "meshprep/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"meshprep: shadow assets for penumbra-wedge soft shadows"};
  app.set_version_flag("--version", WEDGE_VERSION);
  app.require_subcommand(1);
  wedge::meshprep::cli::add_build_command(app);
  wedge::meshprep::cli::add_info_command(app);
  wedge::meshprep::cli::add_check_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return static_cast<int>(wedge::ExitCode::usage);
  } catch (const wedge::WedgeError& error) {
    std::fprintf(stderr, "meshprep: error: %s\n", error.what());
    return static_cast<int>(error.code());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "meshprep: error: %s\n", error.what());
    return static_cast<int>(wedge::ExitCode::output_error);
  }
  return wedge::meshprep::cli::exit_code();
}
