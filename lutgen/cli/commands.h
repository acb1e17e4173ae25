// The lutgen subcommands. Each registers itself on the CLI11 app and runs from its
// callback; errors are WedgeError exceptions that main() maps to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/cli_main.h"
#include "core/json_report.h"

namespace wedge::cli {

/// `lutgen bake sphere3d|ama4d|atan2cube`.
void add_bake_command(CLI::App& app);
/// `lutgen verify FILE`.
void add_verify_command(CLI::App& app);
/// `lutgen fit --max-error E`.
void add_fit_command(CLI::App& app);
/// `lutgen compare SCENE.json`.
void add_compare_command(CLI::App& app);
/// `lutgen chart -o DIR`.
void add_chart_command(CLI::App& app);

}  // namespace wedge::cli
