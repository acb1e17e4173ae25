// A light's emission texture for textured ama4d tables (AAM03, docs/tables.md section 3):
// one non-negative weight per texel, piecewise constant over the texel.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Texel weights, row-major with row 0 at the top of the image (the light's +y edge).
struct LightTexture {
  int width = 0;
  int height = 0;
  std::vector<double> texels;  ///< linear luminance, >= 0, size width*height

  /// Weight of texel (column, row).
  double at(int column, int row) const { return texels[static_cast<size_t>(row) * width + column]; }
};

/// Loads an EXR (any RGB/Y layout; luminance 0.2126 R + 0.7152 G + 0.0722 B) or a PNG
/// (decoded by libpng's simplified API to linear light: its sRGB curve, gamma 2.2). Throws
/// InputError naming the file when it is unreadable, has no texels, holds a negative or non-finite
/// value, or sums to zero (a light that emits nothing).
LightTexture load_light_texture(const std::filesystem::path& file);

/// True when `file` starts with the PNG signature (PNG 1.2, 12.12).
bool has_png_signature(const std::filesystem::path& file);

/// Decodes a PNG held in memory (an asset's embedded light texture) as load_light_texture
/// does a PNG file; `name` names it in errors. Throws InputError.
LightTexture decode_png_light_texture(const std::vector<std::uint8_t>& bytes,
                                      const std::string& name);

}  // namespace wedge
