#include "lutgen/cli/commands.h"

namespace wedge::cli {

int& pending_exit_code() {
  static int code = 0;
  return code;
}

}  // namespace wedge::cli
