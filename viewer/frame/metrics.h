// Error metrics of a frame against a reference visibility dump (pbrt's imgtool in spirit):
// RMS and max absolute error over the surface pixels, the share of pixels off by more
// than 0.05 (the difference picture is viewer/frame/difference_chart.h).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/image_files.h"
#include "viewer/render.h"

namespace wedge::viewer {

/// "V0", "V1", ...: the dump channel of light `light` (docs/dumps.md section 8).
std::string visibility_channel(size_t light);

/// The visibility channel of light `light` in `dump` (a VIS image), or null when the dump
/// has none.
const std::vector<float>* light_visibility(const FloatImage& dump, size_t light);

/// Whether `light` reaches the surface at `pixel` of `frame`: a light with a range does
/// not reach beyond it, and the error metrics do not count a pixel there.
bool within_range(const FrameResult& frame, size_t pixel, const AssetLight& light);

/// The frame's visible fractions as an in-memory VIS image (channels V0, V1, ...).
FloatImage visibility_image(const FrameResult& frame);

/// Errors over all lights and all pixels that show a surface.
struct ErrorMetrics {
  double rms = 0, max = 0, share_over_0_05 = 0;
  size_t pixels = 0;
  /// Where the largest error is, so a user can look at it: pixel (x from the left, y
  /// from the top), light, world position and both values.
  struct Worst {
    int x = 0, y = 0;
    size_t light = 0;
    std::array<float, 3> position{};
    float value = 0, reference = 0;
  } worst;
};

/// Compares `frame` with the V channels of `reference` (same size and light count), over
/// the pixels that show a surface within each light's range. Throws InputError naming
/// `reference_name` when they do not match.
ErrorMetrics compare_visibility(const FrameResult& frame, const FloatImage& reference,
                                const std::vector<AssetLight>& lights,
                                const std::string& reference_name);

/// The median, minimum and maximum of a set of values.
struct Spread {
  double median = 0, min = 0, max = 0;
};

/// The spread of `values` (all 0 for none); for an even count the median is the mean of
/// the two middle values.
Spread spread_of(std::vector<double> values);

}  // namespace wedge::viewer
