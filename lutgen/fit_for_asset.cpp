#include "lutgen/fit_for_asset.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "lutgen/asset_planar_light.h"
#include "lutgen/table_file.h"

namespace wedge {

namespace {

// The shape a light needs a table of, and for a textured light its texture's hash (one
// table per distinct texture).
std::string need_of(const AssetLight& light) {
  if (light.shape != "rect") return "disk";
  if (light.texture.png.empty()) return "rect";
  return "textured " + light.texture.sha256;
}

// The distinct needs of `asset`'s lights in light order, their tables not yet fitted.
std::vector<AssetTableFit> needs_of(const ShadowAsset& asset) {
  std::vector<AssetTableFit> needs;
  std::vector<std::string> keys;
  for (const AssetLight& light : asset.lights) {
    const std::string key = need_of(light);
    auto found = std::find(keys.begin(), keys.end(), key);
    if (found == keys.end()) {
      keys.push_back(key);
      AssetTableFit need;
      need.shape = key.substr(0, key.find(' '));
      if (need.shape == "rect") need.light_shape = make_light_shape("rect", nullptr);
      if (need.shape == "textured") {
        need.light_shape = planar_light_of(light).shape();
        need.texture_file = light.texture.file_name;
        need.texture_sha256 = light.texture.sha256;
      }
      needs.push_back(std::move(need));
      found = keys.end() - 1;
    }
    needs[size_t(found - keys.begin())].lights.push_back(light.name);
  }
  return needs;
}

// The candidates one need tries: every sphere3d parameterization for a sphere light, both
// ama4d layouts for a planar one.
size_t candidates_of(const AssetTableFit& need) {
  return need.shape == "disk" ? sphere3d_parameterization_names().size()
                              : ama4d_layout_names().size();
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "'" : ", '") + name + "'";
  return text;
}

}  // namespace

std::string AssetTableFit::file_name() const {
  const std::string light = shape == "textured" ? shape + "-" + texture_sha256.substr(0, 8) : shape;
  return chosen.kind + "_" + chosen.param + "_" + light + "_" + chosen.dims + ".exr";
}

size_t asset_fit_candidates(const ShadowAsset& asset) {
  size_t count = 0;
  for (const AssetTableFit& need : needs_of(asset)) count += candidates_of(need);
  return count;
}

std::vector<AssetTableFit> fit_tables_for_asset(const ShadowAsset& asset, const FitOptions& options,
                                                const std::function<void()>& advance) {
  if (asset.lights.empty()) throw InputError("the asset has no lights, so it needs no tables");
  std::vector<AssetTableFit> needs = needs_of(asset);
  for (AssetTableFit& need : needs) {
    std::vector<FitCandidate> candidates;
    if (need.shape == "disk") {
      for (const std::string& name : sphere3d_parameterization_names()) {
        candidates.push_back(fit_sphere3d(sphere3d_parameterization(name), options));
        advance();
      }
    } else {
      for (const std::string& layout : ama4d_layout_names()) {
        candidates.push_back(fit_ama4d(*need.light_shape, ama4d_layout(layout), options));
        advance();
      }
    }
    const FitCandidate* best = nullptr;
    for (const FitCandidate& candidate : candidates)
      if (candidate.met && (best == nullptr || candidate.bytes < best->bytes)) best = &candidate;
    if (best == nullptr)
      throw VerificationError(
          "fit: no " + need.shape + " table of the sizes tried meets max error " +
          std::to_string(options.max_error) + " for light " + joined(need.lights));
    need.chosen = *best;
  }
  return needs;
}

nlohmann::json write_asset_tables(const std::vector<AssetTableFit>& fits,
                                  const std::string& asset_name, const FitOptions& options,
                                  const std::filesystem::path& folder) {
  nlohmann::json tables = nlohmann::json::array();
  for (const AssetTableFit& fit : fits) {
    const std::filesystem::path file = folder / fit.file_name();
    VerifyReport report;
    if (fit.chosen.sphere) {
      report = measure_and_write(file, sphere3d_to_exr(*fit.chosen.sphere), *fit.chosen.sphere,
                                 nullptr, options.verify);
    } else {
      Ama4dTable table = *fit.chosen.ama;
      table.texture_file = fit.texture_file;
      table.texture_sha256 = fit.texture_sha256;
      report = measure_and_write(file, ama4d_to_exr(table), table, fit.light_shape.get(),
                                 options.verify);
    }
    nlohmann::json entry = fit.chosen.to_json();
    entry.erase("met");
    entry["maxAbsError"] = report.max_error();
    entry["rmsError"] = report.random.rms;
    entry["file"] = fit.file_name();
    entry["lights"] = fit.lights;
    tables.push_back(entry);
  }
  const nlohmann::json manifest = {
      {"asset", asset_name}, {"maxErrorTarget", options.max_error}, {"tables", tables}};
  write_text_atomically(folder / "tables.json", manifest.dump(2) + "\n");
  return manifest;
}

}  // namespace wedge
