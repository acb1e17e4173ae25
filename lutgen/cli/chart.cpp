#include "lutgen/cli/commands.h"
namespace wedge::cli {
void add_chart_command(CLI::App&) {}
}
