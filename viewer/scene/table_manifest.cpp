#include "viewer/scene/table_manifest.h"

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

namespace {

// The texels of `asset`'s textured light whose texture has SHA-256 `sha`.
std::unique_ptr<CoverageTable> exact_texels(const std::filesystem::path& file,
                                            const ShadowAsset& asset, const std::string& sha) {
  for (const AssetLight& light : asset.lights)
    if (light.shape == AssetLightShape::rect && !light.texture.png.empty() &&
        light.texture.sha256 == sha)
      return exact_coverage_of(light);
  throw InputError(file.string() + ": an exact entry for texture " + sha +
                   ", which no light of the scene has");
}

}  // namespace

std::vector<std::unique_ptr<CoverageTable>> read_table_manifest(const std::filesystem::path& folder,
                                                                const ShadowAsset& asset) {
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
    if (entry.is_object() && entry.contains("kind") && entry["kind"] == "exact") {
      if (!entry.contains("textureSha256") || !entry["textureSha256"].is_string())
        throw InputError(file.string() + ": an exact entry without a \"textureSha256\"");
      tables.push_back(exact_texels(file, asset, entry["textureSha256"].get<std::string>()));
      continue;
    }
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
