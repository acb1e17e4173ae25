// The viewer's files: the visibility and position dumps of docs/dumps.md section 8, a
// shaded PNG screenshot, and the false-colour difference against a reference dump.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/render.h"

namespace wedge::viewer {

/// VIS.exr: FLOAT channels V0, V1, ... with wedge.method, wedge.scene and wedge.lights.
void write_visibility_dump(const std::filesystem::path& file, const FrameResult& frame,
                           const ShadowAsset& asset, const std::string& method,
                           const std::string& scene_name);

/// POS.exr: FLOAT channels X, Y, Z (NaN for background), with the same attributes.
void write_position_dump(const std::filesystem::path& file, const FrameResult& frame,
                         const ShadowAsset& asset, const std::string& method,
                         const std::string& scene_name);

/// A shaded image, 8-bit RGB, top row first: grey Lambert surfaces lit by each light within
/// its range in proportion to its visible fraction, plus ambient; background dark blue.
std::vector<std::uint8_t> shaded_rgb(const FrameResult& frame, const ShadowAsset& asset);

/// shaded_rgb() as a PNG.
void write_screenshot(const std::filesystem::path& file, const FrameResult& frame,
                      const ShadowAsset& asset);

}  // namespace wedge::viewer
