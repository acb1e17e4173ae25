#include "core/json_report.h"

#include "core/atomic_file.h"

namespace wedge {

void write_json_report(const std::filesystem::path& file, const nlohmann::json& report) {
  if (file.empty()) return;
  write_text_atomically(file, report.dump(2) + "\n");
}

}  // namespace wedge
