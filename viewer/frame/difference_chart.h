// wedgeview --difference: a frame's signed error against a reference visibility dump as a
// picture, one panel per light with a shared colour bar, its scale printed on it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "formats/image_files.h"
#include "formats/shadow_asset.h"
#include "viewer/render.h"

namespace wedge::viewer {

/// The colour of a signed error `fraction` of the colour bar's scale (clamped to [-1, 1]):
/// white at 0, then straight towards ColorBrewer RdBu's darkest blue (33, 102, 172) as the
/// frame is too dark (negative) or its darkest red (178, 24, 43) as it is too bright.
/// Along each sign every channel only falls, so a larger error is always darker.
std::array<std::uint8_t, 3> difference_colour(double fraction);

/// The colour bar's end: the 99.5th percentile of the errors |frame - reference| above
/// 1/1000 over the surface pixels each light of `lights` reaches, rounded up to 1, 2 or 5 times a
/// power of ten, from 0.01 to 1. A few outliers past it are drawn at the end colour (the chart says
/// "clipped at").
double difference_scale(const FrameResult& frame, const FloatImage& reference,
                        const std::vector<AssetLight>& lights);

/// Writes the chart of `frame` against `reference` (channels V0, V1, ... as docs/dumps.md
/// section 8 has them) to `png`: one panel per light of `lights`, titled with its name,
/// at one pixel per frame pixel; grey where no surface is seen or the light does not
/// reach (metrics.h, within_range). Returns the scale used.
/// Throws OutputError naming `png` when it cannot be written.
double write_difference_chart(const std::filesystem::path& png, const FrameResult& frame,
                              const FloatImage& reference, const std::vector<AssetLight>& lights);

}  // namespace wedge::viewer
