#include "viewer/table_manifest.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"

namespace wedge::viewer {

namespace {

std::filesystem::path manifest_of(const std::filesystem::path& folder) {
  return folder / "tables.json";
}

}  // namespace

bool has_table_manifest(const std::filesystem::path& folder) {
  return std::filesystem::is_regular_file(manifest_of(folder));
}

std::vector<std::unique_ptr<CoverageTable>> read_table_manifest(
    const std::filesystem::path& folder) {
  const std::filesystem::path file = manifest_of(folder);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json manifest = nlohmann::json::parse(text.str(), nullptr, false);
  if (!in || manifest.is_discarded())
    throw InputError(file.string() + ": not a JSON manifest of lutgen fit --for");
  if (!manifest.contains("tables") || !manifest["tables"].is_array() || manifest["tables"].empty())
    throw InputError(file.string() + ": expected a non-empty \"tables\" array");
  std::vector<std::unique_ptr<CoverageTable>> tables;
  for (const auto& entry : manifest["tables"]) {
    if (!entry.is_object() || !entry.contains("file") || !entry["file"].is_string())
      throw InputError(file.string() + ": a table without a \"file\" name");
    const std::filesystem::path name = entry["file"].get<std::string>();
    if (name.has_parent_path() || name.is_absolute())
      throw InputError(file.string() + ": table \"" + name.string() +
                       "\" is not a file name in the manifest's folder");
    tables.push_back(std::make_unique<CoverageTable>(folder / name));
  }
  return tables;
}

}  // namespace wedge::viewer
