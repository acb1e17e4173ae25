#include "formats/atomic_file.h"
#include "lutgen/cli/commands.h"

namespace wedge::cli {

void write_json_report(const std::filesystem::path& file, const nlohmann::json& report) {
  if (file.empty()) return;
  write_text_atomically(file, report.dump(2) + "\n");
}

int& pending_exit_code() {
  static int code = 0;
  return code;
}

}  // namespace wedge::cli
