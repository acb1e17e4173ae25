#include "formats/light_texture.h"

#include <ImfArray.h>
#include <ImfRgbaFile.h>
#include <png.h>

#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "core/file_io.h"
#include "formats/detail/exr_memory.h"

namespace wedge {

namespace {

// A light texture of more than 4096 x 4096 texels is refused before allocation.
constexpr double kMaxTexels = 4096.0 * 4096.0;

void check_size(const std::filesystem::path& file, double width, double height) {
  if (width <= 0 || height <= 0 || width * height > kMaxTexels) {
    throw InputError(file.string() + ": texture is " +
                     std::to_string(static_cast<long long>(width)) + "x" +
                     std::to_string(static_cast<long long>(height)) +
                     ": expected between 1 and 4096x4096 texels");
  }
}

// Finishes reading a PNG whose header `image` holds (libpng's simplified API), as 16-bit
// linear luminance; `file` names it in errors.
LightTexture finish_png(png_image& image, const std::filesystem::path& file) {
  try {
    check_size(file, image.width, image.height);
  } catch (...) {
    png_image_free(&image);
    throw;
  }
  image.format = PNG_FORMAT_LINEAR_Y;  // 16-bit linear luminance
  std::vector<png_uint_16> pixels(PNG_IMAGE_SIZE(image) / sizeof(png_uint_16));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    throw InputError(file.string() + ": corrupt PNG: " + message);
  }
  LightTexture texture;
  texture.width = static_cast<int>(image.width);
  texture.height = static_cast<int>(image.height);
  texture.texels.reserve(pixels.size());
  for (png_uint_16 value : pixels) texture.texels.push_back(value / 65535.0);
  return texture;
}

LightTexture load_png(const std::filesystem::path& file) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    throw InputError(file.string() + ": not a readable PNG: " + image.message);
  }
  return finish_png(image, file);
}

LightTexture load_exr(const std::filesystem::path& file) {
  ExrFileInput input(file);
  try {
    Imf::RgbaInputFile in(input.stream());
    const Imath::Box2i window = in.dataWindow();
    LightTexture texture;
    texture.width = window.max.x - window.min.x + 1;
    texture.height = window.max.y - window.min.y + 1;
    check_size(file, texture.width, texture.height);
    if (!in.isComplete()) throw InputError(file.string() + ": truncated EXR texture");
    Imf::Array2D<Imf::Rgba> pixels(texture.height, texture.width);
    in.setFrameBuffer(&pixels[0][0] - window.min.x - window.min.y * texture.width, 1,
                      static_cast<size_t>(texture.width));
    in.readPixels(window.min.y, window.max.y);
    texture.texels.reserve(static_cast<size_t>(texture.width) * texture.height);
    for (int y = 0; y < texture.height; ++y) {
      for (int x = 0; x < texture.width; ++x) {
        const Imf::Rgba& p = pixels[y][x];
        texture.texels.push_back(0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b);
      }
    }
    return texture;
  } catch (const WedgeError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError(file.string() + ": not a readable EXR texture: " + error.what());
  }
}

}  // namespace

// Refuses a texture without texels, with a negative or non-finite weight, or black.
LightTexture validated(LightTexture texture, const std::filesystem::path& file) {
  if (texture.width <= 0 || texture.height <= 0 || texture.texels.empty()) {
    throw InputError(file.string() + ": texture has no texels");
  }
  double total = 0;
  for (size_t i = 0; i < texture.texels.size(); ++i) {
    const double value = texture.texels[i];
    if (!std::isfinite(value) || value < 0) {
      throw InputError(file.string() + ": texel (" + std::to_string(i % texture.width) + ", " +
                       std::to_string(i / texture.width) +
                       "): expected a finite non-negative weight, found " + std::to_string(value));
    }
    total += value;
  }
  if (total <= 0)
    throw InputError(file.string() + ": texture is black everywhere (emits no light)");
  return texture;
}

bool has_png_signature(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char signature[8] = {};
  in.read(reinterpret_cast<char*>(signature), 8);
  return in.gcount() == 8 && png_sig_cmp(signature, 0, 8) == 0;
}

LightTexture load_light_texture(const std::filesystem::path& file) {
  require_regular_file(file);
  return validated(has_png_signature(file) ? load_png(file) : load_exr(file), file);
}

LightTexture decode_png_light_texture(const std::vector<std::uint8_t>& bytes,
                                      const std::string& name) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw InputError(name + ": not a readable PNG: " + image.message);
  return validated(finish_png(image, name), name);
}

}  // namespace wedge
