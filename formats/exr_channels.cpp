#include "formats/detail/exr_channels.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>

#include "core/errors.h"

namespace wedge {

ExrChannels read_exr_channels(Imf::InputFile& in, const std::string& name, size_t max_pixels) {
  const Imf::Header& header = in.header();
  const Imath::Box2i window = header.dataWindow();
  ExrChannels image;
  // In 64 bits: a hostile window's corners may be 2^31 apart.
  const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
  const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
  if (width <= 0 || height <= 0 ||
      static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) > max_pixels)
    throw InputError(name + ": data window " + std::to_string(width) + "x" +
                     std::to_string(height) + ": expected 1 to " + std::to_string(max_pixels) +
                     " pixels");
  if (!in.isComplete()) throw InputError(name + ": truncated EXR (not all scan lines present)");
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    image.names.push_back(it.name());
    image.planes.emplace_back(pixels);
  }
  // Slices address pixel (x, y) of the data window at base + x + y * width.
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < image.planes.size(); ++c) {
    char* base = reinterpret_cast<char*>(image.planes[c].data()) -
                 (static_cast<ptrdiff_t>(window.min.x) +
                  static_cast<ptrdiff_t>(window.min.y) * static_cast<ptrdiff_t>(width)) *
                     static_cast<ptrdiff_t>(sizeof(float));
    frame.insert(image.names[c], Imf::Slice(Imf::FLOAT, base, sizeof(float),
                                            sizeof(float) * static_cast<size_t>(width)));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return image;
}

}  // namespace wedge
