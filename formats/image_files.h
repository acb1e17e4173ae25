// Image outputs of the viewer: float EXR images with string attributes (the dumps of
// docs/dumps.md section 8) and 8-bit RGB PNG screenshots. Both are written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wedge {

/// A float image with named channels, row-major from the top row (index y*width + x).
struct FloatImage {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  std::vector<std::vector<float>> channels;
  std::map<std::string, std::string> attributes;  ///< string header attributes
};

/// Writes `image` as a scan-line FLOAT EXR (ZIP). Throws OutputError naming `file`.
void write_float_exr(const std::filesystem::path& file, const FloatImage& image);

/// Reads every channel of an EXR as float, with its string attributes. Throws InputError
/// naming the file when it is not a readable, complete EXR.
FloatImage read_float_exr(const std::filesystem::path& file);

/// Writes 8-bit RGB pixels (3 bytes per pixel, top row first) as PNG.
void write_rgb_png(const std::filesystem::path& file, int width, int height,
                   const std::vector<std::uint8_t>& rgb);

}  // namespace wedge
