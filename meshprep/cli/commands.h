// The meshprep subcommands; each registers itself on the CLI11 app and runs from its
// callback. Errors are WedgeError exceptions that main() maps to exit codes.
#pragma once

#include "core/cli_main.h"

namespace wedge::meshprep::cli {

/// What `meshprep build`'s callback does once its command line parsed.
enum class BuildMode {
  run,         ///< build the assets
  parse_only,  ///< check the flags' values and build nothing (`meshprep plan --build-flags`)
};

/// `meshprep build INPUT... -o OUTDIR`.
void add_build_command(CLI::App& app, BuildMode mode = BuildMode::run);
/// `meshprep info ASSET`.
void add_info_command(CLI::App& app);
/// `meshprep check ASSET`.
void add_check_command(CLI::App& app);
/// `meshprep plan INPUT... -o build.ninja`.
void add_plan_command(CLI::App& app);

}  // namespace wedge::meshprep::cli
