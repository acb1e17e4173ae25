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
  if (light.shape != AssetLightShape::rect) return "disk";
  if (light.texture.png.empty()) return "rect";
  return "textured " + light.texture.sha256;
}

// The distinct needs of `asset`'s lights in light order, and per light which it is.
struct Needs {
  std::vector<std::string> keys;  ///< need_of, each once
  std::vector<size_t> of_light;   ///< per light, its index in keys
};

Needs needs_of(const ShadowAsset& asset) {
  Needs needs;
  for (const AssetLight& light : asset.lights) {
    const std::string key = need_of(light);
    const auto found = std::find(needs.keys.begin(), needs.keys.end(), key);
    needs.of_light.push_back(size_t(found - needs.keys.begin()));
    if (found == needs.keys.end()) needs.keys.push_back(key);
  }
  return needs;
}

// The shape a need's key names: sphere3d's `disk`, `rect` or `textured`.
std::string shape_of(const std::string& key) { return key.substr(0, key.find(' ')); }

// The needs of `asset`, their tables not yet fitted: the lights they serve, and the shape
// of the ama4d candidates (decoding a textured light's PNG).
std::vector<AssetTableFit> unfitted(const ShadowAsset& asset, const Needs& needs) {
  std::vector<AssetTableFit> fits(needs.keys.size());
  for (size_t l = 0; l < asset.lights.size(); ++l) {
    const AssetLight& light = asset.lights[l];
    AssetTableFit& fit = fits[needs.of_light[l]];
    if (fit.lights.empty()) {
      fit.shape = shape_of(needs.keys[needs.of_light[l]]);
      if (fit.shape == "rect") fit.light_shape = make_light_shape("rect", nullptr);
      if (fit.shape == "textured") {
        fit.light_shape = planar_light_of(light).shape();
        fit.texture_file = light.texture.file_name;
        fit.texture_sha256 = light.texture.sha256;
      }
    }
    fit.lights.push_back(light.name);
  }
  return fits;
}

// The candidates a need of shape `shape` tries: every sphere3d parameterization for a
// sphere light, both ama4d layouts for a planar one.
size_t candidates_of(const std::string& shape) {
  return shape == "disk" ? sphere3d_parameterization_names().size() : ama4d_layout_names().size();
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
  for (const std::string& key : needs_of(asset).keys) count += candidates_of(shape_of(key));
  return count;
}

std::vector<AssetTableFit> fit_tables_for_asset(const ShadowAsset& asset, const FitOptions& options,
                                                const std::function<void()>& advance) {
  if (asset.lights.empty()) throw InputError("the asset has no lights, so it needs no tables");
  std::vector<AssetTableFit> needs = unfitted(asset, needs_of(asset));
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
    if (need.shape == "textured" && (best == nullptr || best->bytes > kTexturedTableBudgetBytes)) {
      need.exact = true;
      need.chosen = best != nullptr ? *best : candidates.back();
      continue;
    }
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
    if (fit.exact) {
      tables.push_back({{"kind", "exact"},
                        {"light", "textured"},
                        {"textureSha256", fit.texture_sha256},
                        {"lights", fit.lights},
                        {"reason", "no ama4d table of at most " +
                                       std::to_string(kTexturedTableBudgetBytes >> 20) +
                                       " MiB meets the target, so E comes from the texels, "
                                       "exactly"}});
      continue;
    }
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
