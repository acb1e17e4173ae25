// `lutgen fit --for ASSET.glb`: only the tables a shadow asset's
// lights need, each the smallest that meets the accuracy asked for, and a manifest that
// says which light uses which (docs/tables.md section 6).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "lutgen/fit.h"
#include "lutgen/light_shape.h"

namespace wedge {

/// One table an asset needs, and the lights it serves.
struct AssetTableFit {
  /// The light shape as tables name it: `disk` (a sphere light, served by a sphere3d
  /// table), `rect` (a uniform rectangle) or `textured` (a rectangle with a texture; one
  /// table per distinct texture).
  std::string shape;
  std::vector<std::string> lights;           ///< the names of the lights it serves
  std::string texture_file, texture_sha256;  ///< for `textured`
  std::unique_ptr<LightShape> light_shape;   ///< the ama4d candidates' shape; null for disk
  FitCandidate chosen;                       ///< the smallest candidate that meets the target
  /// `textured` only: no table within kTexturedTableBudgetBytes meets the target (hard
  /// texel edges), so the light's E is evaluated exactly from its texels in the shader
  /// and no table is written; `chosen` then holds the best candidate tried, unused.
  bool exact = false;
  /// The table's file name: kind_param_shape[-texture]_dims.exr (not for `exact`).
  std::string file_name() const;
};

/// The most bytes a textured light's table may take. Beyond it the exact texel term
/// (viewer/shaders/textured_light_term.glsl) is chosen instead: it has no error to speak
/// of and costs about what a table does for a small texture (docs/tables.md section 3).
inline constexpr size_t kTexturedTableBudgetBytes = size_t(2) << 20;

/// The tables `asset`'s lights need: a sphere3d table for its sphere lights (the smallest
/// over every parameterization), and for each planar light shape and texture the smallest
/// ama4d table over both layouts; a texture none of whose tables meets the target within
/// kTexturedTableBudgetBytes is marked `exact`. `advance` is called after each candidate
/// tried. Throws InputError when the asset has no light, VerificationError naming the
/// lights when no candidate meets options.max_error for them. Nothing is written.
std::vector<AssetTableFit> fit_tables_for_asset(const ShadowAsset& asset, const FitOptions& options,
                                                const std::function<void()>& advance);

/// How many candidates fit_tables_for_asset tries for `asset` (for progress).
size_t asset_fit_candidates(const ShadowAsset& asset);

/// Writes each fit's table into `folder` (verified, atomically) and `folder`/tables.json,
/// the manifest, which it returns: {"asset", "maxErrorTarget", "tables": [{"file", "kind",
/// "param", "light", "dims", "bytes", "maxAbsError", "rmsError", "lights"}]}. An `exact`
/// fit writes no table; its entry is {"kind": "exact", "light": "textured",
/// "textureSha256", "lights", "reason"}.
nlohmann::json write_asset_tables(const std::vector<AssetTableFit>& fits,
                                  const std::string& asset_name, const FitOptions& options,
                                  const std::filesystem::path& folder);

}  // namespace wedge
