// lutgen: bakes, verifies, fits, compares and charts penumbra-wedge coverage tables.
#include <cstdio>

#include "formats/errors.h"
#include "lutgen/cli/commands.h"
#include "lutgen/version.h"

int main(int argc, char** argv) {
  CLI::App app{"lutgen: coverage lookup tables for penumbra-wedge soft shadows\n" +
               wedge::generator_string()};
  app.set_version_flag("--version", wedge::generator_string());
  app.require_subcommand(1);
  wedge::cli::add_bake_command(app);
  wedge::cli::add_verify_command(app);
  wedge::cli::add_fit_command(app);
  wedge::cli::add_compare_command(app);
  wedge::cli::add_chart_command(app);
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
    std::fprintf(stderr, "lutgen: error: %s\n", error.what());
    return static_cast<int>(error.code());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "lutgen: error: %s\n", error.what());
    return static_cast<int>(wedge::ExitCode::output_error);
  }
  return wedge::cli::pending_exit_code();
}
