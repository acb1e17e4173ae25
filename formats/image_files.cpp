#include "formats/image_files.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <png.h>

#include "core/atomic_file.h"
#include "core/durable_file.h"
#include "core/errors.h"
#include "formats/detail/exr_channels.h"
#include "formats/detail/exr_memory.h"

namespace wedge {

namespace {

// Dumps are frames, never tables: a modest cap keeps a hostile header from allocating.
constexpr size_t kMaxImagePixels = size_t{1} << 26;

}  // namespace

void write_float_exr(const std::filesystem::path& file, const FloatImage& image) {
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    try {
      Imf::Header header(image.width, image.height);
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const auto& [key, value] : image.attributes)
        header.insert(key, Imf::StringAttribute(value));
      Imf::FrameBuffer frame;
      for (size_t c = 0; c < image.channel_names.size(); ++c) {
        header.channels().insert(image.channel_names[c], Imf::Channel(Imf::FLOAT));
        frame.insert(
            image.channel_names[c],
            Imf::Slice(Imf::FLOAT,
                       reinterpret_cast<char*>(const_cast<float*>(image.channels[c].data())),
                       sizeof(float), sizeof(float) * static_cast<size_t>(image.width)));
      }
      write_exr_durably(temporary, header, frame, image.height, file.string());
    } catch (const WedgeError&) {
      throw;
    } catch (const std::exception& error) {
      throw OutputError(file.string() + ": cannot write EXR: " + error.what());
    }
  });
}

FloatImage read_float_exr(const std::filesystem::path& file) {
  const std::string name = file.string();
  ExrFileInput input(file);
  try {
    Imf::InputFile in(input.stream());
    const Imf::Header& header = in.header();
    FloatImage image;
    for (auto it = header.begin(); it != header.end(); ++it) {
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        image.attributes[it.name()] = text->value();
    }
    ExrChannels read = read_exr_channels(in, name, kMaxImagePixels);
    image.width = read.width;
    image.height = read.height;
    image.channel_names = std::move(read.names);
    image.channels = std::move(read.planes);
    return image;
  } catch (const WedgeError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError(name + ": not a readable EXR: " + error.what());
  }
}

void write_rgb_png(const std::filesystem::path& file, int width, int height,
                   const std::vector<std::uint8_t>& rgb) {
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(width);
    image.height = static_cast<png_uint_32>(height);
    image.format = PNG_FORMAT_RGB;
    png_alloc_size_t size = 0;
    if (!png_image_write_get_memory_size(image, size, 0, rgb.data(), 0, nullptr))
      throw OutputError(file.string() + ": cannot encode PNG: " + image.message);
    std::vector<std::uint8_t> bytes(size);
    if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, rgb.data(), 0, nullptr))
      throw OutputError(file.string() + ": cannot encode PNG: " + image.message);
    write_file_durably(temporary, bytes.data(), size, file.string());
  });
}

}  // namespace wedge
