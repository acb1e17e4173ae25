#include "lutgen/cli/commands.h"
namespace wedge::cli {
void add_fit_command(CLI::App&) {}
}
