// The shared end of every wedgebake CLI's main(): parse with CLI11, run the subcommand,
// and map failures to the exit codes of ARCHITECTURE.md (errors.h). Header-only, so only
// the executables that include it depend on CLI11.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "formats/errors.h"

namespace wedge {

/// Parses `argv` into `app` (whose subcommands do the work in their callbacks) and returns
/// the process exit code: help and version as CLI11 prints them, 1 for a parse error,
/// the error's own code for a WedgeError (its message printed as "TOOL: error: ..."),
/// 4 for any other exception, else `pending_exit_code` (a check that failed).
inline int run_cli(CLI::App& app, int argc, char** argv, const char* tool,
                   const int& pending_exit_code) {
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
    return static_cast<int>(ExitCode::usage);
  } catch (const WedgeError& error) {
    std::fprintf(stderr, "%s: error: %s\n", tool, error.what());
    return static_cast<int>(error.code());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: error: %s\n", tool, error.what());
    return static_cast<int>(ExitCode::output_error);
  }
  return pending_exit_code;
}

}  // namespace wedge
