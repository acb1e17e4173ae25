#include "lutgen/cli/commands.h"
namespace wedge::cli {
void add_compare_command(CLI::App&) {}
}
