// JSON reports of the CLIs (`--json FILE`, docs/architecture.md "CLI behaviour"): stable,
// pretty-printed, written atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace wedge {

/// Writes `report` to `file` atomically, pretty-printed, when `file` is not empty.
void write_json_report(const std::filesystem::path& file, const nlohmann::json& report);

}  // namespace wedge
