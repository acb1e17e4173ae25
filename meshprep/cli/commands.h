// The meshprep subcommands; each registers itself on the CLI11 app and runs from its
// callback. Errors are WedgeError exceptions that main() maps to exit codes.
#pragma once

#include <CLI/CLI.hpp>

namespace wedge::meshprep::cli {

/// `meshprep build INPUT... -o OUTDIR`.
void add_build_command(CLI::App& app);
/// `meshprep info ASSET`.
void add_info_command(CLI::App& app);
/// `meshprep check ASSET`.
void add_check_command(CLI::App& app);

/// The exit code a command sets when it finished without an exception but with a
/// failure to report (3 when `check` finds a defect, 2 when a build input failed).
int& exit_code();

}  // namespace wedge::meshprep::cli
