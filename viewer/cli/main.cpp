// wedgeview: real-time penumbra-wedge shadows from baked assets. Two commands: a scene
// to view (cli/view.cpp) and `wedgeview bench` (cli/bench.cpp).
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "core/suggest.h"
#include "viewer/cli/commands.h"

using wedge::ExitCode;
using wedge::nearest_word;

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "bench")
    return wedge::viewer::cli::bench_main(argc, argv);
  // wedgeview's one subcommand is dispatched by hand, so a typo of it is caught here,
  // before it is taken for a scene file that does not exist.
  if (argc > 1 && argv[1][0] != '-' && !std::filesystem::exists(argv[1]) &&
      !nearest_word(argv[1], {"bench"}).empty()) {
    std::fprintf(stderr,
                 "wedgeview: error: unknown command '%s'; did you mean 'bench'?\n"
                 "Run with --help for more information.\n",
                 argv[1]);
    return static_cast<int>(ExitCode::usage);
  }
  return wedge::viewer::cli::view_main(argc, argv);
}
