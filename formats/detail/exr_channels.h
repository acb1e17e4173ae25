// The one EXR channel reader: every channel of an open scan-line EXR as float planes,
// which the table reader (exr_table.cpp) and the image reader (image_files.cpp) share.
#pragma once

#include <ImfInputFile.h>

#include <string>
#include <vector>

namespace wedge {

/// An EXR's pixels as float planes.
struct ExrChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;          ///< in the header's (alphabetical) order
  std::vector<std::vector<float>> planes;  ///< per channel, rows from the window's top
};

/// Reads every channel of `in` as float. Throws InputError naming `name` when the file
/// is truncated (not every scan line present) or its data window is empty or holds
/// more than `max_pixels` pixels; OpenEXR's own errors pass through for the caller to
/// name.
ExrChannels read_exr_channels(Imf::InputFile& in, const std::string& name, size_t max_pixels);

}  // namespace wedge
